// File / View / Server / Help menus.
#include <algorithm>
#include <array>
#include <optional>
#include <cstdio>
#include <filesystem>
#include <string>

#include "imgui.h"

#include "app/view/heatmap_fields.h"
#include "app/ui/panels.h"
#include "app/view/file_browser.h"
#include "app/view/menu_hints.h"
#include "app/view/shortcuts.h"
#include "app/view/playback.h"
#include "text/safe_text.h"

namespace fieldlens::ui {
namespace {

const char* const kFormationNames[] = {"4-4-2", "4-3-3"};  // assets/formations

// A menu item's key hint, from the shortcut table (app/view/menu_hints.h).
std::string hint(view::MenuCommand command, int arg = 0) { return view::menu_key_hint(command, arg); }

// Shown safe (names are bytes), each a row of its own; a click on a folder goes in, on a
// file puts its real path in the field (a double click opens it).
void folder_entries(view::BrowserState& browser, bool& open, std::string& path, std::optional<std::string>& result) {
  const float footer = ImGui::GetFrameHeightWithSpacing();
  if (ImGui::BeginChild("##entries", ImVec2(0, -footer), true)) {
    std::optional<std::filesystem::path> go_into;
    for (std::size_t i = 0; i < browser.listing.entries.size(); ++i) {
      const view::BrowserEntry& e = browser.listing.entries[i];
      const std::filesystem::path full = browser.folder / e.name;
      ImGui::PushID(static_cast<int>(i));
      const bool chosen = !e.folder && path == full.string();
      if (ImGui::Selectable("##entry", chosen, ImGuiSelectableFlags_AllowDoubleClick)) {
        if (e.folder) {
          go_into = full;
        } else {
          path = full.string();
          if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
            result = path;
            open = false;
          }
        }
      }
      ImGui::SameLine(ImGui::GetStyle().WindowPadding.x);
      const std::string label = text::terminal_safe(e.name) + (e.folder ? "/" : "");
      ImGui::TextUnformatted(label.c_str());
      ImGui::PopID();
    }
    if (browser.listing.entries.empty()) ImGui::TextDisabled("(nothing to open here)");
    if (go_into) {
      browser.folder = *go_into;
      browser.stale = true;
    }
  }
  ImGui::EndChild();
}

// File > Open (logs) and Open what-if scene: a small browser (folders, the filter, the recent
// folders) over a path field that still takes a typed path (Enter opens it).
struct BrowseDialog {
  const char* title;
  const char* prompt;
  view::FileFilter filter;
  bool folder = false;  // choosing a folder (the one shown, or a log typed or clicked in it)
  const char* action = "Open";
};
void browse_dialog(const BrowseDialog& dialog, bool& open, const view::FrameStatus& status, std::string& path,
                   view::BrowserState& browser, std::optional<std::string>& result) {
  if (!open) {
    browser.stale = true;  // read again when it opens next
    return;
  }
  if (browser.folder.empty()) {
    std::error_code ec;
    browser.folder = std::filesystem::current_path(ec);
  }
  if (browser.stale) {
    browser.listing = view::list_folder(browser.folder, dialog.filter);
    browser.stale = false;
    if (dialog.folder) path = browser.folder.string();  // the folder gone into is the choice
  }
  ImGui::SetNextWindowSize(ImVec2(560, 420), ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x / 2, 120), ImGuiCond_Appearing, ImVec2(0.5f, 0));
  if (ImGui::Begin(dialog.title, &open, ImGuiWindowFlags_NoCollapse)) {
    char buffer[1024];
    path.copy(buffer, sizeof buffer - 1);
    buffer[std::min(path.size(), sizeof buffer - 1)] = '\0';
    ImGui::TextUnformatted(dialog.prompt);
    ImGui::SetNextItemWidth(-1);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter = ImGui::InputText("##path", buffer, sizeof buffer, ImGuiInputTextFlags_EnterReturnsTrue);
    path = buffer;
    if (ImGui::Button("Up")) {
      browser.folder = view::parent_folder(browser.folder);
      browser.stale = true;
    }
    ImGui::SameLine();
    const std::vector<std::string> recent = view::recent_folders(status.recent_files);
    ImGui::SetNextItemWidth(-1);
    const std::string shown_folder = text::terminal_safe(browser.folder.string());
    if (ImGui::BeginCombo("##folder", shown_folder.c_str())) {
      if (recent.empty()) ImGui::TextDisabled("(no recent folders yet)");
      for (std::size_t i = 0; i < recent.size(); ++i) {
        ImGui::PushID(static_cast<int>(i));
        if (ImGui::Selectable("##recent")) {
          browser.folder = recent[i];
          browser.stale = true;
        }
        ImGui::SameLine(ImGui::GetStyle().WindowPadding.x);
        ImGui::TextUnformatted(text::terminal_safe(recent[i]).c_str());
        ImGui::PopID();
      }
      ImGui::EndCombo();
    }
    if (!browser.listing.error.empty())
      ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", text::terminal_safe(browser.listing.error).c_str());
    folder_entries(browser, open, path, result);
    if ((enter || ImGui::Button(dialog.action)) && !path.empty()) {
      result = path;
      open = false;
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) open = false;
  }
  ImGui::End();
}

// File: logs, the games of this run, scenes, the screenshot, recording, quit.
void file_menu(view::ViewState& view, const view::FrameStatus& status, view::UiRequests& requests) {
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open log...", hint(view::MenuCommand::OpenLog).c_str())) view.show_open_dialog = true;
    if (ImGui::MenuItem("Analyse folder...")) view.show_analyse_folder_dialog = true;
    if (ImGui::BeginMenu("Recent", !status.recent_files.empty())) {
      for (std::size_t i = 0; i < status.recent_files.size(); ++i) {
        // Paths are bytes: shown safe, opened as they are; the index keeps two look-alikes apart.
        const std::string& f = status.recent_files[i];
        const std::string label = text::terminal_safe(f) + "###recent" + std::to_string(i);
        if (ImGui::MenuItem(label.c_str())) requests.open_path = f;
      }
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Recent games", !status.earlier_games.empty())) {  // of this run
      for (std::size_t i = 0; i < status.earlier_games.size(); ++i) {
        ImGui::PushID(static_cast<int>(i));  // two games may read the same
        if (ImGui::MenuItem(status.earlier_games[i].c_str(), nullptr, status.shown_earlier_game == i))
          requests.show_earlier_game = i;
        ImGui::PopID();
      }
      if (status.can_go_back_to_live) {
        ImGui::Separator();
        if (ImGui::MenuItem("Back to live")) requests.back_to_live = true;
      }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::BeginMenu("New sandbox")) {  // both teams at kick-off, to edit from scratch
      for (const char* l : kFormationNames)
        for (const char* r : kFormationNames) {
          const std::string label = std::string(l) + " vs " + r;
          if (ImGui::MenuItem(label.c_str())) requests.open_sandbox = std::array<std::string, 2>{l, r};
        }
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Open agent logs...")) view.show_open_agent_dialog = true;
    if (ImGui::MenuItem("Open scene...")) view.show_open_scene_dialog = true;
    if (ImGui::MenuItem("Save scene...")) view.show_save_scene_dialog = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Save screenshot (PNG)", hint(view::MenuCommand::SaveScreenshot).c_str()))
      requests.save_screenshot = std::string(view::kScreenshotFile);
    if (ImGui::MenuItem("Record live game", nullptr, status.recording, status.live)) requests.toggle_record = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) requests.quit = true;
    ImGui::EndMenu();
  }
}

// View > What-if: undo, redo and resets, each one undo step.
void what_if_menu(view::ViewState& view) {
  if (ImGui::BeginMenu("What-if")) {
    view::WhatIfEditor& edit = view.what_if;
    if (ImGui::MenuItem("Undo edit", hint(view::MenuCommand::UndoEdit).c_str(), false, edit.history().can_undo())) edit.undo();
    if (ImGui::MenuItem("Redo edit", hint(view::MenuCommand::RedoEdit).c_str(), false, edit.history().can_redo())) edit.redo();
    const bool selected_edited =
        view.selected && edit.layer().is_edited(model::ObjectRef::of(*view.selected));
    if (ImGui::MenuItem("Reset selected player", hint(view::MenuCommand::ResetSelected).c_str(), false, selected_edited))
      edit.reset(model::ObjectRef::of(*view.selected));
    if (ImGui::MenuItem("Reset ball", nullptr, false, edit.layer().is_edited(model::ObjectRef::ball())))
      edit.reset(model::ObjectRef::ball());
    if (ImGui::MenuItem("Reset all edits", hint(view::MenuCommand::ResetAllEdits).c_str(), false, !edit.empty())) edit.reset_all();
    ImGui::EndMenu();
  }
}

// View > Heatmap field: S, D or the fitted xG model (the heatmap turned on with it).
void heatmap_field_menu(view::ViewState& view) {
  if (!ImGui::BeginMenu("Heatmap field")) return;
  for (const view::HeatmapFieldName& f : view::kHeatmapFields)
    if (ImGui::MenuItem(std::string(f.label).c_str(), nullptr, view.overlay_options.heatmap_field == f.field)) {
      view.overlay_options.heatmap_field = f.field;
      view.overlays.set(view::Overlay::Heatmap, true);
    }
  ImGui::EndMenu();
}

// View: the overlays, the panels, the camera, d unit and the what-if edits.
void view_menu(view::ViewState& view) {
  if (ImGui::BeginMenu("View")) {
    for (std::size_t i = 0; i < view::kOverlayNames.size(); ++i) {
      const auto overlay = static_cast<view::Overlay>(i);
      const bool implemented = view::overlay_implemented(overlay);
      std::string label(view::kOverlayNames[i]);
      if (!implemented) label += " (not yet)";
      bool on = view.overlays[overlay];
      const std::string key = hint(view::MenuCommand::Overlay, static_cast<int>(i));
      if (ImGui::MenuItem(label.c_str(), key.c_str(), &on, implemented)) view.overlays.set(overlay, on);
    }
    ImGui::SetNextItemWidth(120);
    ImGui::SliderInt("trail cycles", &view.overlay_options.trail_length, 5, 300);
    heatmap_field_menu(view);
    ImGui::Separator();
    ImGui::MenuItem("Stamina bars", hint(view::MenuCommand::StaminaBars).c_str(), &view.show_stamina);
    ImGui::MenuItem("View cones", hint(view::MenuCommand::ViewCones).c_str(), &view.show_view_cones);
    ImGui::MenuItem("Offside lines", hint(view::MenuCommand::OffsideLines).c_str(), &view.show_offside_lines);
    ImGui::MenuItem("Side panel", hint(view::MenuCommand::SidePanel).c_str(), &view.show_side_panel);
    ImGui::MenuItem("Inspector", nullptr, &view.show_inspector);
    ImGui::MenuItem("Decision strip", nullptr, &view.show_decision_strip);
    ImGui::MenuItem("Player types", hint(view::MenuCommand::PlayerTypes).c_str(), &view.show_player_types);
    ImGui::MenuItem("Model parameters", nullptr, &view.show_model_panel);
    ImGui::MenuItem("Analysis", nullptr, &view.show_analysis_panel);
    ImGui::MenuItem("Agent (debug logs)", nullptr, &view.show_agent_panel);
    ImGui::Separator();
    if (ImGui::MenuItem("Fit pitch", hint(view::MenuCommand::FitPitch).c_str())) view.camera = view::fit(view.camera);
    if (ImGui::MenuItem("Swap sides", hint(view::MenuCommand::SwapSides).c_str(), view.camera.swapped)) view.camera = view::swap_sides(view.camera);
    float d_unit = static_cast<float>(view.params.d_unit);
    ImGui::SetNextItemWidth(120);
    if (ImGui::SliderFloat("d unit (m)", &d_unit, 0.1f, 20.0f, "%.2f", ImGuiSliderFlags_Logarithmic))
      view.params.d_unit = d_unit;
    ImGui::Separator();
    what_if_menu(view);
    ImGui::EndMenu();
  }
}

void server_menu(const view::ViewState& view, const view::FrameStatus& status, view::UiRequests& requests) {
  if (ImGui::BeginMenu("Server")) {
    if (ImGui::MenuItem("Connect to 127.0.0.1:6000", nullptr, false, !status.live)) requests.connect = true;
    if (ImGui::MenuItem("Disconnect", nullptr, false, status.live)) requests.disconnect = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Kick off", hint(view::MenuCommand::KickOff).c_str(), false, status.live)) requests.kick_off = true;
    if (ImGui::MenuItem("Drop ball", nullptr, false, status.live)) requests.drop_ball = true;
    ImGui::Separator();
    // Only on request: players by (dispplayer ..), the ball by (move (ball) ..) or a drop ball.
    if (ImGui::MenuItem("Apply what-if to server", nullptr, false, status.live && !view.what_if.empty()))
      requests.apply_what_if = true;
    ImGui::EndMenu();
  }
}

// Right of the menus: the last server reply, back to live, the offer to connect.
void menu_bar_notes(const view::FrameStatus& status, view::UiRequests& requests) {
  if (!status.server_reply.empty()) {
    ImGui::Separator();
    ImGui::TextDisabled("%s", text::shortened(text::terminal_safe(status.server_reply), 200).c_str());  // server text
  }
  if (status.can_go_back_to_live) {
    ImGui::Separator();
    if (ImGui::SmallButton("an earlier game: back to live")) requests.back_to_live = true;
  }
  if (status.server_offer && !status.live) {
    ImGui::Separator();
    if (ImGui::SmallButton("A server answers on 127.0.0.1:6000: connect")) requests.connect = true;
  }
}

}  // namespace

float main_menu(view::ViewState& view, const view::FrameStatus& status, view::UiRequests& requests,
                std::string& open_path_buffer, std::string& scene_path_buffer, OpenBrowsers& browsers) {
  float height = 0;
  if (ImGui::BeginMainMenuBar()) {
    file_menu(view, status, requests);
    view_menu(view);
    server_menu(view, status, requests);
    if (ImGui::BeginMenu("Help")) {
      ImGui::MenuItem("Shortcuts", hint(view::MenuCommand::Help).c_str(), &view.show_help);
      ImGui::EndMenu();
    }
    menu_bar_notes(status, requests);
    height = ImGui::GetWindowSize().y;
    ImGui::EndMainMenuBar();
  }
  browse_dialog({"Open game log", "Path of a .rcg or .rcg.gz:", view::FileFilter::GameLogs}, view.show_open_dialog,
                status, open_path_buffer, browsers.logs, requests.open_path);
  browse_dialog({"Analyse folder", "The logs of this folder (and those under it), or one log:",
                 view::FileFilter::GameLogs, true, "Analyse"},
                view.show_analyse_folder_dialog, status, browsers.analyse_path, browsers.analyse, requests.analyse_folder);
  browse_dialog({"Open what-if scene", "Path of a scene .json:", view::FileFilter::Scenes}, view.show_open_scene_dialog,
                status, scene_path_buffer, browsers.scenes, requests.open_scene);
  save_scene_dialog(view.show_save_scene_dialog, browsers.scene_save, requests.save_scene);
  browse_dialog({"Open agent logs", "Folder of the agents' TEAM-UNUM.log / .dcl (librcsc --log_dir):",
                 view::FileFilter::AgentLogs, true, "Open this folder"},
                view.show_open_agent_dialog, status, browsers.agent_path, browsers.agent_logs, requests.open_agent_logs);
  return height;
}

}  // namespace fieldlens::ui
