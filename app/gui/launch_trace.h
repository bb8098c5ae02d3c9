#pragma once
// FIELDLENS_TRACE_STARTUP=1 (LaunchTuning::trace_startup): the window's launch on stderr, one
// line a step with the wall time since exec, the thread's CPU and how long it waited for a core
// (94444cc:BENCHMARKS.md "App: launch"), then when the first frame with shows and the whole log are on
// screen. Off, it prints nothing and costs nothing.
#include <cstddef>
#include <string>

namespace fieldlens::gui {

// Milliseconds since this process was started (exec included), from /proc/self/stat's
// starttime and CLOCK_BOOTTIME; -1 without /proc.
double ms_since_process_start();

class LaunchTrace {
 public:
  explicit LaunchTrace(bool on) : on_(on) {}
  bool on() const { return on_; }
  // "startup: WHAT at N ms (THREAD CPU N ms, waiting for a core N ms)"; `thread` names the
  // calling thread.
  void step(const char* what, const char* thread = "main thread") const;
  // "startup: TEXT" as it is.
  void note(const std::string& text) const;
  // After each presented frame: once, when the first frame with shows is on screen, and once
  // when the whole log is (both wait for GL to finish drawing first).
  void presented(std::size_t shows, bool whole_log);

 private:
  bool on_;
  bool traced_first_ = false;
  bool traced_loaded_ = false;
};

}  // namespace fieldlens::gui
