#pragma once
// Every platform tuning of the window's launch and frames, and the measurement hooks, in one
// struct read from the environment once, at the start of main (launch_tuning_from_environment),
// and passed down; nothing else reads these switches. Each tuning is on by default and has a
// switch that turns it off, so one can be measured against its absence (94444cc:BENCHMARKS.md "App:
// launch" and "App: window CPU" say what each bought on the machine it was measured on).
// A switch is on when its variable's value starts with '1'.
#include <functional>
#include <string>

namespace fieldlens::gui {

struct LaunchTuning {
  // -- platform tunings (process-wide ones are applied by main and run_window only) --
  bool huge_pages = true;         // exec again with glibc.malloc.hugetlb=1 (huge_pages.h); FIELDLENS_NO_HUGE_PAGES=1
                                  // (or GLIBC_TUNABLES=glibc.malloc.hugetlb=0) keeps 4 KB pages
  bool keep_freed_memory = true;  // malloc keeps what is freed (render/keep_freed_memory.h); FIELDLENS_NO_KEEP_FREED_MEMORY=1
  bool driver_preload = true;     // Mesa loads on its own thread (driver_preload.h); FIELDLENS_NO_DRIVER_PRELOAD=1
  bool own_glx_context = true;    // our GLX context, not GLFW's (glx_context.h); FIELDLENS_GLFW_CONTEXT=1
  bool shm_prefault = true;       // the back buffer's pages mapped on a thread (shared_buffer_prefault.h);
                                  // FIELDLENS_NO_SHM_PREFAULT=1
  bool partial_redraw = true;     // redraw and present only what changed (window_present.h); FIELDLENS_FULL_REDRAW=1
  bool llvmpipe_one_thread = true;  // LP_NUM_THREADS=0 unless the user set it; FIELDLENS_LLVMPIPE_THREADS=1
  bool compose_cache = true;      // libX11's compiled Compose table cached (compose_cache.h); FIELDLENS_NO_COMPOSE_CACHE=1
  bool cpu_control_field = true;  // pitch control's values from the CPU grid on a software rasteriser
                                  // (render::ControlSource); FIELDLENS_SHADER_CONTROL_FIELD=1 keeps the shader

  // -- measurement hooks (benchmarks, the window tests), off by default --
  int exit_after_frames = 0;       // FIELDLENS_EXIT_AFTER_FRAMES=N
  std::string screenshot_at_exit;  // FIELDLENS_SCREENSHOT_AT_EXIT=PNG (with exit_after_frames)
  bool autoplay = false;           // FIELDLENS_AUTOPLAY=1
  bool trace_startup = false;      // FIELDLENS_TRACE_STARTUP=1
  bool exit_when_loaded = false;   // FIELDLENS_EXIT_WHEN_LOADED=1
  bool trace_view = false;         // FIELDLENS_TRACE_VIEW=1
};

// `lookup` is getenv's shape: the value of a variable, nullptr when unset.
using EnvLookup = std::function<const char*(const char*)>;
LaunchTuning launch_tuning_from(const EnvLookup& lookup);
LaunchTuning launch_tuning_from_environment();

// The process-wide tunings every command shares (malloc's settings): main calls it once,
// before any thread starts.
void apply_process_tuning(const LaunchTuning& tuning);
// The window's process-wide ones that must come before glfwInit (LP_NUM_THREADS, which Mesa
// reads when the GL context is made, and the Compose cache, which glfwInit's X input method
// reads): run_window calls it.
void apply_window_tuning(const LaunchTuning& tuning);

}  // namespace fieldlens::gui
