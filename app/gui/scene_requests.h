#pragma once
// What the window does for File > New sandbox / Open scene / Save scene, and for a log or
// server opened over a what-if: kept out of the GLFW loop so tests run it headless.
#include <string>

#include "app/gui/game_session.h"
#include "app/scene/scene_file.h"
#include "app/view/view_state.h"

namespace fieldlens::gui {

// Both teams at kick-off in formations `left` / `right` ("4-4-2", "4-3-3"), no edits.
// Empty on success, else the message.
std::string open_sandbox(GameSession& session, view::ViewState& view, const std::string& left,
                         const std::string& right);
// A scene file: its base world becomes the timeline, the rest goes into the view as
// `render --scene` puts it. On an error nothing changes; the message names the path.
std::string open_scene(GameSession& session, view::ViewState& view, const std::string& path);
void open_scene(GameSession& session, view::ViewState& view, const scene::Scene& scene, std::string label);
// The recorded show at view.current, the view's edits, d_unit, formations and selection.
std::string save_scene(const GameSession& session, const view::ViewState& view, const std::string& path);
// Another log or server: the what-if edits, scene formations and selection belong to the
// old world, so they go (undo history included).
void forget_what_if(view::ViewState& view);

}  // namespace fieldlens::gui
