#pragma once
// The GLFW window: the same frame::Frame as headless, fed by GLFW input; redraws only
// when something changed (events, playback, new live shows).
#include <string>

namespace fieldlens::gui {

struct WindowOptions {
  std::string log_path;      // empty: the sample
  std::string connect_host;  // non-empty: live
  int monitor_version = 5;   // the (dispinit version N) it connects with
  bool probe_server = true;  // offer to connect when a server answers on 127.0.0.1:6000
  int exit_after_frames = 0; // > 0: quit after that many frames (benchmarks, smoke tests)
  std::string screenshot_at_exit;  // with exit_after_frames: PNG of the last frame
  bool autoplay = false;           // start playing (CPU measurements)
  bool trace_startup = false;      // print when the first frame and the full log are on screen
  bool exit_when_loaded = false;   // quit after the first frame that shows the whole log (launch benchmark)
  bool trace_view = false;         // print the field's place, selection and play/pause changes (tests)
};

// 0 on a normal close; 1 when no window could be made (message printed).
int run_window(const WindowOptions& options);

}  // namespace fieldlens::gui
