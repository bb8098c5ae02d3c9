// The heterogeneous player types of the game as a table (Ctrl+H).
#include "imgui.h"

#include "app/ui/panels.h"

namespace fieldlens::ui {

void player_types_panel(view::ViewState& view, const model::PlayerTypes& types) {
  ImGui::SetNextWindowSize(ImVec2(760, 300), ImGuiCond_FirstUseEver);
  // Low on the left: the help window opens top centre and the inspector top right.
  ImGui::SetNextWindowPos(ImVec2(20, ImGui::GetIO().DisplaySize.y - 370), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Player types", &view.show_player_types)) {
    if (types.empty()) ImGui::TextDisabled("No player_type received.");
    const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY |
                                  ImGuiTableFlags_SizingFixedFit;
    if (!types.empty() && ImGui::BeginTable("types", 10, flags)) {
      for (const char* h : {"id", "speed_max", "stamina_inc", "decay", "inertia", "dash_rate", "size",
                            "kickable", "kick_rand", "kick_power_rate"})
        ImGui::TableSetupColumn(h);
      ImGui::TableSetupScrollFreeze(0, 1);
      ImGui::TableHeadersRow();
      for (const model::PlayerType& t : types) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn(); ImGui::Text("%d", t.id);
        for (double v : {t.player_speed_max, t.stamina_inc_max, t.player_decay, t.inertia_moment,
                         t.dash_power_rate, t.player_size, t.kickable_margin, t.kick_rand, t.kick_power_rate}) {
          ImGui::TableNextColumn();
          ImGui::Text("%.5g", v);
        }
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace fieldlens::ui
