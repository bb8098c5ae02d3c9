// F1: every shortcut.
#include "imgui.h"

#include "app/ui/panels.h"

namespace fieldlens::ui {

const std::vector<Shortcut>& shortcuts() {
  static const std::vector<Shortcut> list = {
      {"Space", "play / pause"},
      {"Left / Right", "step one show (Ctrl: 10)"},
      {"Home / End", "first / last show"},
      {"G / Ctrl+G", "next / previous goal"},
      {"Ctrl+Up / Ctrl+Down", "faster / slower (0.25x .. 16x)"},
      {"click", "select the player under the cursor"},
      {"1..9, 0, -", "select left player 1..11 (Ctrl: right team)"},
      {"A / L / R", "auto-select the player nearest the ball (L / R: of the left / right team)"},
      {"U", "unselect"},
      {"wheel", "zoom about the cursor"},
      {"right / middle drag", "pan"},
      {"left drag", "what-if: move a player or the ball (wheel: turn the body)"},
      {"Esc / Shift+Esc", "what-if: reset all / the selected player"},
      {"Ctrl+Z / Ctrl+Y", "what-if: undo / redo an edit"},
      {"right click", "what-if: add a player at the cursor, remove the one under it"},
      {"Delete", "what-if: take the selected player off the pitch"},
      {"I / Z / X", "fit the pitch / zoom in / zoom out"},
      {"Ctrl+R", "swap sides"},
      {"S / V / O", "stamina bars / view cones / offside lines"},
      {"F2 .. F7", "overlays: heatmap, arcs, gradient, decisions, zones, trust"},
      {"Ctrl+O", "open a log"},
      {"F11", "full screen"},
      {"Ctrl+H", "player-type table"},
      {"Ctrl+K", "kick off (live)"},
      {"Ctrl+L", "back to live"},
      {"F1", "this help"},
  };
  return list;
}

void help_panel(view::ViewState& view) {
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x / 2, 80), ImGuiCond_FirstUseEver, ImVec2(0.5f, 0));
  if (ImGui::Begin("Shortcuts", &view.show_help, ImGuiWindowFlags_AlwaysAutoResize)) {
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
      for (const Shortcut& s : shortcuts()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.keys);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.action);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace fieldlens::ui
