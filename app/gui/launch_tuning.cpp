#include "app/gui/launch_tuning.h"

#include <cstdlib>

#include "app/gui/compose_cache.h"
#include "app/render/keep_freed_memory.h"

namespace fieldlens::gui {

LaunchTuning launch_tuning_from(const EnvLookup& lookup) {
  const auto set = [&](const char* name) {
    const char* value = lookup(name);
    return value && *value == '1';
  };
  LaunchTuning t;
  t.huge_pages = !set("FIELDLENS_NO_HUGE_PAGES");
  t.keep_freed_memory = !set("FIELDLENS_NO_KEEP_FREED_MEMORY");
  t.driver_preload = !set("FIELDLENS_NO_DRIVER_PRELOAD");
  t.own_glx_context = !set("FIELDLENS_GLFW_CONTEXT");
  t.shm_prefault = !set("FIELDLENS_NO_SHM_PREFAULT");
  t.partial_redraw = !set("FIELDLENS_FULL_REDRAW");
  t.llvmpipe_one_thread = !set("FIELDLENS_LLVMPIPE_THREADS");
  t.compose_cache = !set("FIELDLENS_NO_COMPOSE_CACHE");
  t.cpu_control_field = !set("FIELDLENS_SHADER_CONTROL_FIELD");
  if (const char* frames = lookup("FIELDLENS_EXIT_AFTER_FRAMES")) t.exit_after_frames = std::atoi(frames);
  if (const char* shot = lookup("FIELDLENS_SCREENSHOT_AT_EXIT")) t.screenshot_at_exit = shot;
  t.autoplay = set("FIELDLENS_AUTOPLAY");
  t.trace_startup = set("FIELDLENS_TRACE_STARTUP");
  t.exit_when_loaded = set("FIELDLENS_EXIT_WHEN_LOADED");
  t.trace_view = set("FIELDLENS_TRACE_VIEW");
  return t;
}

LaunchTuning launch_tuning_from_environment() {
  return launch_tuning_from([](const char* name) { return static_cast<const char*>(std::getenv(name)); });
}

void apply_process_tuning(const LaunchTuning& tuning) {
  if (tuning.keep_freed_memory) render::keep_freed_memory();
}

void apply_window_tuning(const LaunchTuning& tuning) {
  // llvmpipe rasterises on this thread instead of handing each frame to its worker threads
  // (a user's own LP_NUM_THREADS wins): the window's playing frames are small, and the
  // hand-offs cost more CPU than they share out (94444cc:BENCHMARKS.md "App: window CPU, ImGui's X
  // round trips and llvmpipe's threads").
  if (tuning.llvmpipe_one_thread) setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  if (tuning.compose_cache) use_compose_cache();
}

}  // namespace fieldlens::gui
