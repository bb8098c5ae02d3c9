#pragma once
// What the window does with the requests of a frame (menus, shortcuts) that reach the game
// session: open a log or a scene, connect, apply the what-if edits, an earlier game of this
// run or back to the live one, kick off, drop the ball, record ... Kept out of the GLFW loop so tests run it headless; the window itself handles
// only what needs it (full screen, quit, a screenshot of its back buffer).
#include <string>

#include "app/gui/game_session.h"
#include "app/gui/referee_reply.h"
#include "app/gui/settings.h"
#include "app/view/frame_status.h"
#include "app/view/view_state.h"
#include "model/world_state.h"

namespace fieldlens::gui {

struct RequestTargets {
  GameSession& session;
  view::ViewState& view;
  Settings& settings;                // a log opened goes to the recent files
  view::FrameStatus& status;         // the apply report goes to the menu bar
  const model::WorldState& shown;    // the frame's world, edits applied (apply what-if, drop ball)
  std::string connect_host = "127.0.0.1:6000";
  int monitor_version = 5;
  RefereeWatch* referee = nullptr;   // the pitch menu's referee calls and their replies
};

// Each in the order the requests struct lists them; failures are reported on stderr
// ("fieldlens: ...") and change nothing else.
void dispatch_requests(const view::UiRequests& requests, RequestTargets& targets);

// "fieldlens-YYYYmmdd-HHMMSS.rcg.gz" for a recording started now.
std::string recording_file_name();

}  // namespace fieldlens::gui
