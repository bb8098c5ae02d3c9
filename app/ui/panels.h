#pragma once
// The ImGui panels around the field, one file each. Each reads the view state and the
// source, and changes only the view state (or asks the host via UiRequests).
#include <vector>

#include "app/render/frame_renderer.h"
#include "app/view/show_source.h"
#include "app/view/view_state.h"
#include "model/player_type.h"
#include "model/world_state.h"

namespace fieldlens::ui {

// The main menu bar; returns its height in pixels.
float main_menu(view::ViewState& view, const render::FrameStatus& status, render::UiRequests& requests,
                std::string& open_path_buffer);
// The timeline strip at the bottom: play/pause, speed, scrubber with goal and play-mode
// marks. Returns its height.
inline constexpr float kTimelineHeight = 58.0f;
struct ScrubberRect {
  float x = 0, y = 0, width = 0, height = 0;
};
ScrubberRect timeline_panel(view::ViewState& view, const view::ShowSource& source,
                     const std::vector<view::TimelineMark>& marks, const render::FrameStatus& status);
// The selected player of `world` (the edited world), with the model's numbers for it.
void inspector_panel(view::ViewState& view, const model::WorldState& world,
                     const model::FieldGeometry& field, const model::PlayerTypes& types);
void player_types_panel(view::ViewState& view, const model::PlayerTypes& types);
void help_panel(view::ViewState& view);
// Shortcut list (shown by the help window, and in README).
struct Shortcut {
  const char* keys;
  const char* action;
};
const std::vector<Shortcut>& shortcuts();

}  // namespace fieldlens::ui
