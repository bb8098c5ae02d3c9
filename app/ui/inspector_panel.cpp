// The selected player: position, velocity, body/neck, stamina, the model's numbers and
// decision for it (of the edited world), type and its parameters.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "imgui.h"

#include "app/render/field_layers.h"
#include "app/view/formations.h"
#include "app/ui/panels.h"
#include "app/view/what_if_analysis.h"
#include "model/decision_text.h"
#include "text/safe_text.h"

namespace fieldlens::ui {

namespace {

void model_section(const view::ViewState& view, const model::WorldState& world, const model::FieldGeometry& field,
                   const model::PlayerTypes& types, model::PlayerRef player) {
  const auto a = view::analyse_player(world, field, types, player, view.params.d_unit, view::formations_for(view));
  if (!a) return;
  const model::ShotEvaluation& s = a->shot;
  ImGui::Text("S %.4f  d %.2f  alpha %.1f deg", s.s, s.d, s.alpha * 180.0 / 3.14159265358979);
  ImGui::Text("f %.3f / f_max %.3f  xi %d (%d+%d)", s.kick.f, s.kick.f_max, s.interference.xi(),
              s.interference.in_triangle, s.interference.pressing);
  ImGui::Text("D %.5f  (own goal d %.2f)", a->defensive, a->own_d);
  ImGui::Text("(4) dD/dd %.3g  dD/da %.3g", a->paper_gradient.x(), a->paper_gradient.y());
  ImGui::Text("grad D %.3g %.3g /m", a->field_gradient.x(), a->field_gradient.y());
  if (a->believe && a->holder)
    ImGui::Text("Believe to %c%d %.3g%s", model::side_char(a->holder->side), a->holder->unum, *a->believe,
                a->trusted ? " (trusted)" : "");
  else if (a->holder && a->holder->side != player.side)
    ImGui::Text("holder %c%d (opponent)", model::side_char(a->holder->side), a->holder->unum);
  else if (a->holder)
    ImGui::TextUnformatted("ball holder");
  if (a->decision) {
    const std::string role(model::role_name(a->decision->role));
    ImGui::TextWrapped("%s: %s", role.c_str(), a->reason.c_str());
  }
}

}  // namespace

void inspector_section(view::ViewState& view, const model::WorldState& world, const model::FieldGeometry& field,
                       const model::PlayerTypes& types) {
  if (!view.selected || view.selected->unum < 1 || view.selected->unum > model::kMaxPlayersPerSide) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("no player selected: click one, or A for the ball holder");
    ImGui::PopStyleColor();
    return;
  }
  const model::Player& p = world.player(view.selected->side, view.selected->unum);
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::Text("Player %c%d%s", model::side_char(p.side), p.unum, view.auto_select ? "  (following the ball)" : "");
  ImGui::SameLine(std::max(0.0f, ImGui::GetContentRegionMax().x - ImGui::CalcTextSize("unselect").x - 8));
  if (ImGui::SmallButton("unselect")) {
    view.selected.reset();
    view.auto_select = false;
    return;
  }
  {
    if (!p.on_pitch()) {
      ImGui::TextDisabled("not on the pitch");
    } else {
      ImGui::Text("%s%s", text::shortened(text::terminal_safe(world.team(p.side).name), 60).c_str(),
                  p.is_goalie() ? "  (goalie)" : "");
      ImGui::Text("position  %7.2f %7.2f", p.position.x(), p.position.y());
      ImGui::Text("velocity  %7.3f %7.3f  |v| %.3f", p.velocity.x(), p.velocity.y(), p.velocity.norm());
      ImGui::Text("body %7.1f deg  neck %6.1f deg", p.body_deg, p.neck_deg);
      ImGui::Text("view %s %.0f deg", p.view_high ? "high" : "low", p.view_width_deg);
      ImGui::Text("stamina %.0f  effort %.3f  recovery %.3f", p.stamina, p.effort, p.recovery);
      if (p.stamina_capacity >= 0) ImGui::Text("capacity %.0f", p.stamina_capacity);
      const double ball = (world.ball.position - p.position).norm();
      ImGui::Text("ball at %.2f m", ball);
      if (view.what_if.layer().is_edited(model::ObjectRef::of(p.ref())))
        ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "what-if edit (Shift+Esc resets)");
      ImGui::Separator();
      model_section(view, world, field, types, p.ref());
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
}

}  // namespace fieldlens::ui
