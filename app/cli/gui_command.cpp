// `fieldlens` with no subcommand: the window; with no display, one headless frame instead.
// The window's tunings and measurement hooks come from the environment through
// app/gui/launch_tuning.h, read once in main.
#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/cli/commands.h"
#include "app/cli/debug_port_options.h"
#include "app/gui/launch_tuning.h"
#include "app/gui/settings.h"
#include "app/gui/window.h"
#include "app/headless/headless_renderer.h"
#include "app/view/decision_strip_owner.h"
#include "app/view/game_loading.h"
#include "app/view/timeline_source.h"
#include "app/view/xg_models.h"
#include "text/safe_text.h"

namespace fieldlens::cli {
namespace {

// Paths and a log's fault messages are bytes: shown safe on the terminal.
using text::terminal_safe;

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

int headless_first_frame(const GuiOptions& options, const std::optional<model::XgModel>& xg) {
  const monitor::LoadResult loaded =
      options.log_path.empty() ? view::load_sample() : monitor::load_rcg_file(options.log_path);
  const std::string label = options.log_path.empty() ? view::sample_name() : options.log_path;
  const std::filesystem::path out = headless_frame_path();
  if (loaded.error)
    std::fprintf(stderr, "fieldlens: %s: %s\n", terminal_safe(label).c_str(),
                 terminal_safe(loaded.error->message).c_str());
  if (loaded.timeline->empty()) {
    std::fprintf(stderr, "fieldlens: no display, and %s has no shows to draw\n", terminal_safe(label).c_str());
    return kExitFailure;
  }
  std::string error;
  auto renderer = headless::HeadlessRenderer::create(1280, 800, error);
  if (!renderer) {
    std::fprintf(stderr, "fieldlens: no headless OpenGL either: %s\n", error.c_str());
    return kExitFailure;
  }
  const view::TimelineSource source(loaded.timeline);
  // What the window would open with: the user's settings (the analysis on by default), the
  // ball holder selected, the decision strip filled.
  view::ViewState view;
  std::string warning;
  gui::apply_settings(gui::load_settings(gui::settings_path(), &warning), view);
  view.xg_model = xg;
  if (!warning.empty()) std::fprintf(stderr, "fieldlens: %s\n", terminal_safe(warning).c_str());
  view::DecisionStripOwner decisions;
  decisions.update(loaded.timeline, view, /*loading=*/false);
  view::FrameStatus status;
  status.source_label = label;
  if (const view::DecisionSeries* series = decisions.series()) {
    series->wait_for(source.size(), 10000);  // a whole game is ~80 ms
    status.decisions = series;
  }
  const headless::Image image = renderer->render(view, source, status, 3);
  if (!headless::write_png(out.string(), image, error)) {
    std::fprintf(stderr, "fieldlens: no display, and %s\n", terminal_safe(error).c_str());
    return kExitFailure;
  }
  std::printf("fieldlens: no display (DISPLAY/WAYLAND_DISPLAY unset); wrote the first frame of %s to %s\n",
              terminal_safe(label).c_str(), terminal_safe(out.string()).c_str());
  return kExitOk;
}

}  // namespace

std::optional<std::array<int, 2>> parse_geometry(std::string_view text) {
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string_view::npos) return std::nullopt;
  const auto number = [](std::string_view digits) -> std::optional<int> {
    int value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec != std::errc{} || end != digits.data() + digits.size() || value < 100 || value > 16384) return std::nullopt;
    return value;
  };
  const auto width = number(text.substr(0, x)), height = number(text.substr(x + 1));
  if (!width || !height) return std::nullopt;
  return std::array<int, 2>{*width, *height};
}

void add_gui_options(CLI::App& root, GuiOptions& options, MonitorStyleOptions& monitor_style) {
  root.add_option("log", options.log_path, "Game log (.rcg or .rcg.gz) to open in the GUI");
  root.add_option("--connect", options.connect_host, "Connect live to rcssserver as a monitor")
      ->expected(0, 1)
      ->default_str("127.0.0.1:6000");
  root.add_option("--monitor-version", options.monitor_version,
                  "Monitor protocol for --connect: 1, 2 (binary) or 3, 4, 5 (text)")
      ->check(CLI::Range(1, 5))
      ->capture_default_str();
  root.add_option("--server-host", monitor_style.server_host,
                  "As rcssmonitor: connect to this server (with --server-port; default 127.0.0.1)");
  root.add_option("--server-port", monitor_style.server_port,
                  "As rcssmonitor: connect to this monitor port (default 6000)")
      ->check(CLI::Range(1, 65535));
  root.add_flag("--auto-reconnect,!--no-auto-reconnect", options.auto_reconnect,
                "After the server has been silent, ask it again (default on)");
  root.add_option("--geometry", monitor_style.geometry, "Window size WxH, e.g. 1600x1000 (default: the last size)");
  add_debug_port_options(root, options);
  root.add_option("--agent-logs", options.agent_logs,
                  "Folder of the agents' librcsc TEAM-UNUM.log / .dcl (plain or .gz; default: the log's folder, if "
                  "it holds them): the Agent panel, overlays agent and belief");
  root.add_option("--xg-model", options.xg_model,
                  "The model of the \"xG (fitted)\" heatmap, a `fieldlens analyse --save-model` file (default: the bundled one)");
}

std::optional<std::string> finish_gui_options(const CLI::App& root, const MonitorStyleOptions& monitor_style,
                                              GuiOptions& options) {
  options.connect = root.count("--connect") > 0;
  if (options.connect && options.connect_host.empty()) options.connect_host = "127.0.0.1:6000";
  const bool monitor_style_server = root.count("--server-host") > 0 || root.count("--server-port") > 0;
  if (monitor_style_server && options.connect)
    return "--server-host / --server-port: give either them or --connect, not both";
  if (monitor_style_server) {
    if (monitor_style.server_host.empty() && root.count("--server-host") > 0) return "--server-host: empty host";
    const std::string host = monitor_style.server_host.empty() ? "127.0.0.1" : monitor_style.server_host;
    options.connect = true;
    options.connect_host = host + ":" + std::to_string(monitor_style.server_port ? monitor_style.server_port : 6000);
  }
  if (auto error = finish_debug_port_options(options)) return error;
  if (!monitor_style.geometry.empty()) {
    const auto size = parse_geometry(monitor_style.geometry);
    if (!size) return "--geometry: expected WxH with each side 100..16384, such as 1600x1000";
    options.window_width = (*size)[0];
    options.window_height = (*size)[1];
  }
  return std::nullopt;
}

int run_gui(const GuiOptions& options, const gui::LaunchTuning& tuning) {
  if (!options.log_path.empty() && !std::filesystem::exists(options.log_path)) {
    std::fprintf(stderr, "fieldlens: no such log: %s\n", terminal_safe(options.log_path).c_str());
    return kExitBadUsage;
  }
  if (std::error_code ec; !options.agent_logs.empty() && !std::filesystem::is_directory(options.agent_logs, ec)) {
    std::fprintf(stderr, "fieldlens: --agent-logs: no such folder: %s\n", terminal_safe(options.agent_logs).c_str());
    return kExitBadUsage;
  }
  std::optional<model::XgModel> xg;
  if (!options.xg_model.empty()) {
    std::string error;
    xg = view::read_xg_model(options.xg_model, error);
    if (!xg) {
      std::fprintf(stderr, "fieldlens: --xg-model %s\n", terminal_safe(error).c_str());
      return kExitBadUsage;
    }
  }
  if (!has_display()) return headless_first_frame(options, xg);
  gui::WindowOptions window;
  window.xg_model = xg;
  window.log_path = options.log_path;
  if (options.connect) window.connect_host = options.connect_host;
  window.monitor_version = options.monitor_version;
  window.auto_reconnect = options.auto_reconnect;
  if (options.debug_port > 0)
    window.debug_bind = monitor::UdpEndpoint{options.debug_ip, static_cast<std::uint16_t>(options.debug_port)};
  window.window_width = options.window_width;
  window.window_height = options.window_height;
  window.agent_logs = options.agent_logs;
  window.tuning = tuning;
  const int rc = gui::run_window(window);
  if (rc == gui::kWindowFailed)
    std::fprintf(stderr, "fieldlens: could not open a window; try `fieldlens render --sample --cycle 1100 --out f.png`\n");
  return rc == 0 ? kExitOk : kExitFailure;
}

}  // namespace fieldlens::cli
