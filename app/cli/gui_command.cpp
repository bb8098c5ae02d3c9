// `fieldlens` with no subcommand: the window; with no display, one headless frame instead.
// The window's tunings and measurement hooks come from the environment through
// app/gui/launch_tuning.h, read once in main.
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/cli/commands.h"
#include "app/gui/launch_tuning.h"
#include "app/gui/window.h"
#include "app/headless/headless_renderer.h"
#include "app/view/game_loading.h"
#include "app/view/timeline_source.h"

namespace fieldlens::cli {
namespace {

bool has_display() {
  const char* x = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (wayland && *wayland);
}

std::filesystem::path headless_frame_path() {
  if (const char* runtime = std::getenv("XDG_RUNTIME_DIR"); runtime && *runtime) {
    std::error_code ec;
    if (std::filesystem::is_directory(runtime, ec)) return std::filesystem::path(runtime) / "fieldlens-frame.png";
  }
  return std::filesystem::temp_directory_path() / "fieldlens-frame.png";
}

int headless_first_frame(const GuiOptions& options) {
  const monitor::LoadResult loaded =
      options.log_path.empty() ? view::load_sample() : monitor::load_rcg_file(options.log_path);
  const std::string label = options.log_path.empty() ? view::sample_name() : options.log_path;
  const std::filesystem::path out = headless_frame_path();
  if (loaded.error) std::fprintf(stderr, "fieldlens: %s: %s\n", label.c_str(), loaded.error->message.c_str());
  if (loaded.timeline->empty()) {
    std::fprintf(stderr, "fieldlens: no display, and %s has no shows to draw\n", label.c_str());
    return kExitFailure;
  }
  std::string error;
  auto renderer = headless::HeadlessRenderer::create(1280, 800, error);
  if (!renderer) {
    std::fprintf(stderr, "fieldlens: no headless OpenGL either: %s\n", error.c_str());
    return kExitFailure;
  }
  const view::TimelineSource source(loaded.timeline);
  view::ViewState view;
  view::FrameStatus status;
  status.source_label = label;
  const headless::Image image = renderer->render(view, source, status, 3);
  if (!headless::write_png(out.string(), image, error)) {
    std::fprintf(stderr, "fieldlens: no display, and %s\n", error.c_str());
    return kExitFailure;
  }
  std::printf("fieldlens: no display (DISPLAY/WAYLAND_DISPLAY unset); wrote the first frame of %s to %s\n",
              label.c_str(), out.c_str());
  return kExitOk;
}

}  // namespace

int run_gui(const GuiOptions& options, const gui::LaunchTuning& tuning) {
  if (!options.log_path.empty() && !std::filesystem::exists(options.log_path)) {
    std::fprintf(stderr, "fieldlens: no such log: %s\n", options.log_path.c_str());
    return kExitBadUsage;
  }
  if (!has_display()) return headless_first_frame(options);
  gui::WindowOptions window;
  window.log_path = options.log_path;
  if (options.connect) window.connect_host = options.connect_host;
  window.monitor_version = options.monitor_version;
  window.tuning = tuning;
  const int rc = gui::run_window(window);
  if (rc == gui::kWindowFailed)
    std::fprintf(stderr, "fieldlens: could not open a window; try `fieldlens render --sample --cycle 1100 --out f.png`\n");
  return rc == 0 ? kExitOk : kExitFailure;
}

}  // namespace fieldlens::cli
