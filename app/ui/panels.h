#pragma once
// The ImGui panels around the field, one file each. Each reads the view state and the
// source, and changes only the view state (or asks the host via UiRequests).
#include <optional>
#include <string>
#include <vector>

#include "app/render/heatmap_inputs.h"
#include "app/render/pitch_control_inputs.h"
#include "app/view/field_transform.h"
#include "app/view/file_browser.h"
#include "app/view/frame_status.h"
#include "app/view/save_dialog.h"
#include "app/view/show_source.h"
#include "app/view/trails.h"
#include "app/view/view_state.h"
#include "model/player_type.h"
#include "model/world_state.h"

namespace fieldlens::ui {

// The main menu bar; returns its height in pixels.
// File > Open (logs) and Open what-if scene are small file browsers (app/view/file_browser.h)
// over the typed path; their folders and listings live here between frames.
struct OpenBrowsers {
  view::BrowserState logs, scenes, agent_logs;
  view::SaveDialogState scene_save = [] {  // File > Save scene (save_scene_dialog.cpp)
    view::SaveDialogState s;
    s.name = "fieldlens-scene.json";
    return s;
  }();
  view::BrowserState analyse;  // File > Analyse folder
  std::string analyse_path;
  std::string agent_path;  // File > Open agent logs: the folder typed or chosen
};
// File > Save scene: the file browser in its save mode (app/view/save_dialog.h): the folders,
// the .json files, a name field, and a question before a file is written over. A chosen
// path goes into `result`.
void save_scene_dialog(bool& open, view::SaveDialogState& state, std::optional<std::string>& result);
float main_menu(view::ViewState& view, const view::FrameStatus& status, view::UiRequests& requests,
                std::string& open_path_buffer, std::string& scene_path_buffer, OpenBrowsers& browsers);
// The timeline strip at the bottom: play/pause, speed, scrubber with goal and play-mode
// marks and, when the host computes status.decisions, the decision strip under it
// (possession, the holder's decision, its S over the game with shots and goals marked;
// hover says cycle + decision + S, a click seeks there). Returns where both were drawn.
inline constexpr float kTimelineHeight = 58.0f;
inline constexpr float kDecisionStripHeight = 46.0f;  // added to kTimelineHeight when shown
struct StripRect {
  float x = 0, y = 0, width = 0, height = 0;
};
struct ScrubberRect {
  float x = 0, y = 0, width = 0, height = 0;
  StripRect strip;  // zero size when the strip is not shown
};
ScrubberRect timeline_panel(view::ViewState& view, const view::ShowSource& source,
                     const std::vector<view::TimelineMark>& marks, const view::FrameStatus& status);
// The panel docked right of the pitch, from under the menu to the timeline: its sections one
// under the other (side_panel.cpp lists them: a new panel adds a row there), resized by
// dragging its left edge, hidden by F9. side_panel_width: what it takes of a display that
// wide (0 when hidden); the field gets the rest.
inline constexpr float kSidePanelMinWidth = 220.0f;
inline constexpr float kSidePanelMaxShare = 0.4f;  // of the display's width
inline constexpr float kSplitterWidth = 6.0f;
float side_panel_width(const view::ViewState& view, float display_width);
struct PanelRect {
  float x = 0, y = 0, width = 0, height = 0;
};
void side_panel(view::ViewState& view, const PanelRect& rect, const model::WorldState& world,
                const model::FieldGeometry& field, const model::PlayerTypes& types, const view::FrameStatus& status,
                view::UiRequests& requests, const view::ShowSource& source);
// The side panel's sections, drawn inside it.
// The selected player of `world` (the edited world), with the model's numbers for it.
void inspector_section(view::ViewState& view, const model::WorldState& world, const model::FieldGeometry& field,
                       const model::PlayerTypes& types);
void player_types_panel(view::ViewState& view, const model::PlayerTypes& types);
// The selected agent's debug data (status.agent): its messages of the shown cycle by level,
// the find box (jumps the timeline), the belief-error strip. Only with debug data (or while
// it opens / when opening failed).
bool agent_section_available(const view::FrameStatus& status);
void agent_section(view::ViewState& view, const view::ShowSource& source, const view::FrameStatus& status,
                   const model::WorldState& world);
// The field's right-click popup (open it with ImGui::OpenPopup(kFieldMenuId)): add the
// lowest free unum of either side at the click, remove the player under it. Edits go
// through view.what_if, one undo step each.
inline constexpr const char* kFieldMenuId = "##field_menu";
struct FieldMenuTarget {
  model::Vec2 at = model::Vec2::Zero();  // field point of the click
  std::optional<model::PlayerRef> player;  // under the click
};
// Live (`requests` set), it also holds the referee controls (referee_menu_items).
void field_menu(view::ViewState& view, const model::WorldState& world, const FieldMenuTarget& target,
                view::UiRequests* requests = nullptr);
void referee_menu_items(const FieldMenuTarget& target, const std::optional<model::PlayerRef>& selected,
                        view::UiRequests& requests);
// An item of the field menu (ImGui::MenuItem), noted in field_menu_items.
bool field_menu_item(const char* label, const char* shortcut = nullptr, bool enabled = true);
// The field menu's items as the last frame drew them (empty when it is closed): their labels and
// centres in screen pixels, for the headless tests that click them.
struct MenuItemSpot {
  std::string label;
  float x = 0, y = 0;
  bool enabled = true;
};
const std::vector<MenuItemSpot>& field_menu_items();
// The trails overlay (view::trails): the ball's white, the selected player's pink, fading.
void trails_overlay(const view::Trails& trails, const view::FieldTransform& transform, const view::Viewport& viewport);
// The measuring tool's line (view.measure) and its readout (view::measure_text), over the pitch.
void measure_overlay(const view::MeasureLine& line, const std::vector<std::string>& text,
                     const view::FieldTransform& transform, const view::Viewport& viewport);
// F1: every row of the shortcut table (app/view/shortcuts.h).
void help_panel(view::ViewState& view);
// The model's parameters and the overlays' options (View > Model parameters): every overlay
// follows the values at once.
void model_params_section(view::ViewState& view);
// View > Analysis panel: status.analysis's shots (a click: requests.show_shot), the summary,
// the fitted d_unit with Apply, the baselines, the reliability diagram and the S distribution.
void analysis_section(view::ViewState& view, const view::FrameStatus& status, view::UiRequests& requests);
// Where the last frame drew the first shot row it drew and the Apply button (screen pixels;
// rows 0 / no apply when not drawn): for the headless tests that click them.
struct AnalysisPanelLayout {
  float x = 0, y = 0, width = 0, row_height = 0;
  int first_row = 0;
  std::size_t rows = 0;
  bool apply = false;
  float apply_x = 0, apply_y = 0;  // the button's centre
};
const AnalysisPanelLayout& analysis_panel_layout();
// The field point under the cursor, if it is over the pitch and no drag or widget has the mouse.
std::optional<model::Vec2> hovered_pitch_point(const view::FieldTransform& transform,
                                               const view::Viewport& field_viewport, bool dragging,
                                               double pitch_length, double pitch_width);
// Under the cursor over the field, with the heatmap on: the value there and its d, alpha,
// xi, from the model at that exact point (not read back from the texture).
void heatmap_tooltip(const render::HeatmapInputs& inputs, const view::FieldTransform& transform,
                     const view::Viewport& field_viewport, bool dragging);
// The same for dominance / pitch control: who is first there, the sides' times, the value.
void pitch_control_tooltip(const render::PitchControlInputs& inputs, const view::FieldTransform& transform,
                           const view::Viewport& field_viewport, bool dragging);

}  // namespace fieldlens::ui
