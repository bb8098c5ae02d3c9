// F1: every shortcut, from the table the keys are bound by.
#include "imgui.h"

#include "app/ui/panels.h"
#include "app/view/shortcuts.h"

namespace fieldlens::ui {

void help_panel(view::ViewState& view) {
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x / 2, 80), ImGuiCond_FirstUseEver, ImVec2(0.5f, 0));
  if (ImGui::Begin("Shortcuts", &view.show_help, ImGuiWindowFlags_AlwaysAutoResize)) {
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
      for (const view::Shortcut& s : view::shortcuts()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.keys.c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.help.c_str());
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace fieldlens::ui
