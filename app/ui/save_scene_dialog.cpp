// File > Save scene: the file browser in its save mode; the choices are app/view/save_dialog.h's.
#include <algorithm>
#include <filesystem>
#include <string>

#include "imgui.h"

#include "app/ui/panels.h"
#include "text/safe_text.h"

namespace fieldlens::ui {
namespace {

constexpr const char* kExtension = ".json";

// The folder's entries, shown safe (names are bytes): a click goes into a folder or takes a
// file's name; a double click on a file saves over it (after the question).
void save_entries(view::SaveDialogState& s, float footer, std::optional<std::string>& result, bool& open) {
  if (ImGui::BeginChild("##entries", ImVec2(0, -footer), true)) {
    std::optional<view::BrowserEntry> clicked;
    bool save_it = false;
    for (std::size_t i = 0; i < s.browser.listing.entries.size(); ++i) {
      const view::BrowserEntry& e = s.browser.listing.entries[i];
      ImGui::PushID(static_cast<int>(i));
      if (ImGui::Selectable("##entry", !e.folder && e.name == s.name, ImGuiSelectableFlags_AllowDoubleClick)) {
        clicked = e;
        save_it = !e.folder && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left);
      }
      ImGui::SameLine(ImGui::GetStyle().WindowPadding.x);
      ImGui::TextUnformatted((text::terminal_safe(e.name) + (e.folder ? "/" : "")).c_str());
      ImGui::PopID();
    }
    if (s.browser.listing.entries.empty()) ImGui::TextDisabled("(no folders or scenes here)");
    if (clicked) view::click_entry(s, *clicked);
    if (save_it) {
      if (const auto path = view::press_save(s, kExtension)) {
        result = path->string();
        open = false;
      }
    }
  }
  ImGui::EndChild();
}

// The name field and Save / Cancel, or the question before writing over a file.
void save_footer(view::SaveDialogState& s, std::optional<std::string>& result, bool& open) {
  std::optional<std::filesystem::path> chosen;
  if (s.overwrite) {
    ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "%s exists. Write over it?",
                       text::terminal_safe(s.overwrite->string()).c_str());
    if (ImGui::Button("Overwrite")) chosen = view::answer_overwrite(s, true);
    ImGui::SameLine();
    if (ImGui::Button("Keep it")) view::answer_overwrite(s, false);
  } else {
    char buffer[1024];
    s.name.copy(buffer, sizeof buffer - 1);
    buffer[std::min(s.name.size(), sizeof buffer - 1)] = '\0';
    ImGui::SetNextItemWidth(-140);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter = ImGui::InputText("##name", buffer, sizeof buffer, ImGuiInputTextFlags_EnterReturnsTrue);
    s.name = buffer;
    ImGui::SameLine();
    if (ImGui::Button("Save") || enter) chosen = view::press_save(s, kExtension);
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) open = false;
    if (!s.problem.empty())
      ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", text::terminal_safe(s.problem).c_str());
  }
  if (chosen) {
    result = chosen->string();
    open = false;
  }
}

}  // namespace

void save_scene_dialog(bool& open, view::SaveDialogState& s, std::optional<std::string>& result) {
  if (!open) {
    s.browser.stale = true;  // read again when it opens next
    s.overwrite.reset();
    s.problem.clear();
    return;
  }
  if (s.browser.folder.empty()) {
    std::error_code ec;
    s.browser.folder = std::filesystem::current_path(ec);
  }
  if (s.browser.stale) {
    s.browser.listing = view::list_folder(s.browser.folder, view::FileFilter::Scenes);
    s.browser.stale = false;
  }
  ImGui::SetNextWindowSize(ImVec2(560, 420), ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x / 2, 120), ImGuiCond_Appearing, ImVec2(0.5f, 0));
  if (ImGui::Begin("Save what-if scene", &open, ImGuiWindowFlags_NoCollapse)) {
    ImGui::TextUnformatted("Save the shown world, its edits, d unit, formations and selection as (.json):");
    if (ImGui::Button("Up")) {
      s.browser.folder = view::parent_folder(s.browser.folder);
      s.browser.stale = true;
    }
    ImGui::SameLine();
    ImGui::TextUnformatted(text::terminal_safe(s.browser.folder.string()).c_str());
    if (!s.browser.listing.error.empty())
      ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", text::terminal_safe(s.browser.listing.error).c_str());
    save_entries(s, ImGui::GetFrameHeightWithSpacing() * 2.2f, result, open);
    save_footer(s, result, open);
  }
  ImGui::End();
}

}  // namespace fieldlens::ui
