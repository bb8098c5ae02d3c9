#pragma once
// One window's loop over the game session, the frame and the presenter: wait for work, draw a
// frame (only when something changed: an event, playback, new shows, the strip filling in, a
// reply), present it (window_present.h: whole or only what changed), then carry out what the
// user asked (request_dispatch.h, and the window's own: full screen, quit, screenshots).
#include <chrono>
#include <optional>

#include "app/frame/frame.h"
#include "app/gui/agent_session.h"
#include "app/gui/game_session.h"
#include "app/gui/referee_reply.h"
#include "app/gui/gl_window.h"
#include "app/gui/launch_trace.h"
#include "app/gui/settings.h"
#include "monitor/server_probe.h"
#include "app/gui/view_trace.h"
#include "app/gui/window.h"
#include "app/gui/window_present.h"
#include "app/render/partial_frame.h"
#include "app/view/decision_strip_owner.h"
#include "app/view/frame_status.h"
#include "app/view/shot_analysis.h"
#include "app/view/view_state.h"

namespace fieldlens::gui {

class WindowLoop {
 public:
  // With the window's context current and ImGui's backends bound.
  WindowLoop(const WindowOptions& options, GameSession& session, Settings& settings, GlWindow& window,
             LaunchTrace& trace);

  bool closing() const;
  // Waits for events: forever-ish when idle (0 % CPU), until the next show while playing, a
  // short while when live, loading or the strip fills in (new shows come without events).
  // True when a frame is to be drawn.
  bool wait_for_work();
  // Builds, draws and presents one frame; returns what the user asked in it.
  view::UiRequests draw_frame();
  // Carries out the requests of the frame just drawn.
  void handle(const view::UiRequests& requests);

  const view::ViewState& view() const { return view_; }
  // kWindowClosed, or kWindowHookFailed when the screenshot at exit could not be written.
  int exit_code() const { return exit_code_; }

 private:
  double wait_timeout() const;
  bool something_changed(double dt);
  void update_status();
  void present_frame(const view::UiRequests& requests);
  void save_screenshot(const std::string& path, bool has_pixels, int width, int height, bool at_exit);

  const WindowOptions& options_;
  GameSession& session_;
  Settings& settings_;
  GlWindow& window_;
  LaunchTrace& trace_;
  frame::Frame frame_;
  WindowPresent present_;
  render::PartialRedraw partial_;
  view::ViewState view_;
  view::FrameStatus status_;
  RefereeWatch referee_;  // the pitch menu's referee calls, their replies to the menu bar
  view::DecisionStripOwner decisions_;  // the strip's series, in step with the timeline and the model
  view::ShotAnalysis analysis_;          // the Analysis panel's and the strip's shots
  std::optional<view::ShotJump> pending_jump_;  // a shot clicked in a log still loading
  AgentSession agent_;                  // the agents' debug data (Agent panel, agent / belief layers)
  std::optional<monitor::ServerProbe> probe_;  // offers to connect to a server on 127.0.0.1:6000
  ViewTrace view_trace_;
  std::string live_status_;
  std::size_t seen_revision_ = static_cast<std::size_t>(-1);
  int settle_frames_ = 3;  // ImGui needs a frame or two after a change to settle
  int frames_ = 0;
  bool last_frame_ = false;
  std::chrono::steady_clock::time_point last_wake_ = std::chrono::steady_clock::now();
  int exit_code_ = kWindowClosed;
};

}  // namespace fieldlens::gui
