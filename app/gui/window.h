#pragma once
// The GLFW window: the same frame::Frame as headless, fed by GLFW input; redraws only
// when something changed (events, playback, new live shows).
#include <optional>
#include <string>

#include "app/gui/launch_tuning.h"
#include "monitor/udp_socket.h"
#include "model/xg_model.h"

namespace fieldlens::gui {

struct WindowOptions {
  std::string log_path;      // empty: the sample
  std::string connect_host;  // non-empty: live
  int monitor_version = 5;   // the (dispinit version N) it connects with
  bool auto_reconnect = true;  // after a silence, ask the server again
  // Live: where the agents' debug-server messages come in (--debug-host:--debug-port); none: off.
  std::optional<monitor::UdpEndpoint> debug_bind;
  int window_width = 0, window_height = 0;  // > 0: this size instead of the saved one
  std::optional<model::XgModel> xg_model;  // the xG heatmap's model (--xg-model); none: the bundled one
  bool probe_server = true;  // offer to connect when a server answers on 127.0.0.1:6000
  std::string agent_logs;    // a folder of the agents' TEAM-UNUM.log / .dcl (else the one beside the log, if any)
  // The platform tunings and the measurement hooks: exit_after_frames (> 0: quit after that
  // many frames), screenshot_at_exit (with it: a PNG of the last frame), autoplay, trace_startup
  // (when the first frame and the full log are on screen), exit_when_loaded (quit after the first
  // frame that shows the whole log), trace_view (the field's place, selection, play/pause).
  LaunchTuning tuning;
};

inline constexpr int kWindowClosed = 0;      // a normal close
inline constexpr int kWindowFailed = 1;      // no window could be made (GLFW, the window, its GL context)
inline constexpr int kWindowHookFailed = 2;  // it ran, but the screenshot at exit could not be written

int run_window(const WindowOptions& options);

}  // namespace fieldlens::gui
