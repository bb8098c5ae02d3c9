// The selected player: position, velocity, body/neck, stamina, type and its parameters.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "imgui.h"

#include "app/ui/panels.h"

namespace fieldlens::ui {

void inspector_panel(view::ViewState& view, const model::WorldState& world, const model::PlayerTypes& types) {
  if (!view.selected || view.selected->unum < 1 || view.selected->unum > model::kMaxPlayersPerSide) return;
  const model::Player& p = world.player(view.selected->side, view.selected->unum);
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 10, 30), ImGuiCond_Always, ImVec2(1, 0));
  ImGui::SetNextWindowSize(ImVec2(std::min(300.0f, io.DisplaySize.x * 0.4f), 0), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.85f);
  bool open = true;
  char title[64];
  std::snprintf(title, sizeof title, "Player %c%d###inspector", model::side_char(p.side), p.unum);
  if (ImGui::Begin(title, &open, ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove)) {
    if (!p.on_pitch()) {
      ImGui::TextDisabled("not on the pitch");
    } else {
      ImGui::Text("%s%s", world.team(p.side).name.c_str(), p.is_goalie() ? "  (goalie)" : "");
      ImGui::Text("position  %7.2f %7.2f", p.position.x(), p.position.y());
      ImGui::Text("velocity  %7.3f %7.3f  |v| %.3f", p.velocity.x(), p.velocity.y(), p.velocity.norm());
      ImGui::Text("body %7.1f deg  neck %6.1f deg", p.body_deg, p.neck_deg);
      ImGui::Text("view %s %.0f deg", p.view_high ? "high" : "low", p.view_width_deg);
      ImGui::Text("stamina %.0f  effort %.3f  recovery %.3f", p.stamina, p.effort, p.recovery);
      if (p.stamina_capacity >= 0) ImGui::Text("capacity %.0f", p.stamina_capacity);
      const double ball = (world.ball.position - p.position).norm();
      ImGui::Text("ball at %.2f m", ball);
      ImGui::Separator();
      const bool known = p.type_id >= 0 && static_cast<std::size_t>(p.type_id) < types.size();
      char header[48];
      std::snprintf(header, sizeof header, "type %d###type", p.type_id);
      // Open by default only where there is room for it.
      ImGui::SetNextItemOpen(io.DisplaySize.y >= 700, ImGuiCond_Appearing);
      if (ImGui::CollapsingHeader(header) && known) {
        const model::PlayerType& t = types[static_cast<std::size_t>(p.type_id)];
        if (ImGui::BeginTable("type", 2, ImGuiTableFlags_SizingStretchProp)) {
          const auto row = [](const char* name, double value) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(name);
            ImGui::TableNextColumn();
            ImGui::Text("%.5g", value);
          };
          row("player_speed_max", t.player_speed_max);
          row("stamina_inc_max", t.stamina_inc_max);
          row("player_decay", t.player_decay);
          row("inertia_moment", t.inertia_moment);
          row("dash_power_rate", t.dash_power_rate);
          row("player_size", t.player_size);
          row("kickable_margin", t.kickable_margin);
          row("kick_rand", t.kick_rand);
          row("extra_stamina", t.extra_stamina);
          row("effort_max", t.effort_max);
          row("effort_min", t.effort_min);
          row("kick_power_rate", t.kick_power_rate);
          ImGui::EndTable();
        }
      } else if (!known) {
        ImGui::TextDisabled("(type parameters not received)");
      }
    }
  }
  ImGui::End();
  if (!open) view.selected.reset();
}

}  // namespace fieldlens::ui
