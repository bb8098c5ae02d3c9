#include "app/gui/window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>
#include <memory>

#include "app/gui/driver_preload.h"
#include "app/gui/game_session.h"
#include "app/gui/gl_window.h"
#include "app/gui/launch_trace.h"
#include "app/gui/settings.h"
#include "app/gui/window_loop.h"
#include "app/gui/window_setup.h"
#include "app/gui/x_error_handler.h"

namespace fieldlens::gui {
namespace {

void report(const std::string& message) {
  if (!message.empty()) std::fprintf(stderr, "fieldlens: %s\n", message.c_str());
}

// The game first: a log starts loading on its own thread before GLFW, X and GL come up
// (together ~250 ms of this thread's CPU: libGL/LLVM loading, the GLX context, shaders).
void start_game(GameSession& session, const WindowOptions& options, Settings& settings, const LaunchTrace& trace,
                std::shared_ptr<LoopWaker> waker) {
  session.set_auto_reconnect(options.auto_reconnect);
  session.set_debug_port(options.debug_bind);
  session.on_loaded([waker, trace_startup = trace.on()] {
    LaunchTrace(trace_startup).step("log loaded", "loader thread");
    waker->wake();
  });
  std::string error;
  if (!options.connect_host.empty()) {
    if (!session.connect(options.connect_host, error, options.monitor_version)) {
      report(error);
      session.open_sample();
    }
  } else if (!options.log_path.empty()) {
    // One parse thread: the second core is the loader's only while this thread makes the
    // window; helper threads would take turns on this thread's core (94444cc:BENCHMARKS.md "App: launch").
    if (session.open_log(options.log_path, error, 1)) {
      add_recent(settings, options.log_path);
    } else {
      report(error + "; showing the sample");
      session.open_sample();
    }
  } else {
    session.open_sample();
  }
  trace.step("log loader started");
}

void save_window_settings(const std::filesystem::path& file, const view::ViewState& view, GLFWwindow* window,
                          Settings& settings) {
  int width = 0, height = 0;
  glfwGetWindowSize(window, &width, &height);
  remember_view(view, width, height, settings);
  std::string error;
  if (!save_settings(file, settings, &error)) report(error);
}

}  // namespace

int run_window(const WindowOptions& options) {
  LaunchTrace trace(options.tuning.trace_startup);
  trace.step("run_window");
  DriverPreload driver_preload(options.tuning.driver_preload);  // Mesa and LLVM load on their own thread
  const auto settings_file = settings_path();
  std::string warning;
  Settings settings = load_settings(settings_file, &warning);
  report(warning);
  if (options.window_width > 0 && options.window_height > 0) {
    settings.window_width = options.window_width;
    settings.window_height = options.window_height;
  }
  GameSession session;
  const auto waker = std::make_shared<LoopWaker>();
  start_game(session, options, settings, trace, waker);

  apply_window_tuning(options.tuning);  // before glfwInit and the GL context read them
  GlfwLibrary glfw(waker);
  if (!glfw.ok()) return kWindowFailed;
  driver_preload.glfw_ready();
  trace.step("glfwInit");
  const ImGuiSession imgui;
  trace.step("ImGui context and font atlas");
  const auto window = GlWindow::open(settings.window_width, settings.window_height, options.tuning, driver_preload, trace);
  if (!window) return kWindowFailed;
  const ImGuiGlBackend imgui_gl;
  trace.step("ImGui init");
  if (!imgui_gl.ok()) return kWindowFailed;

  int exit_code = kWindowClosed;
  {
    WindowLoop loop(options, session, settings, *window, trace);
    while (!loop.closing())
      if (loop.wait_for_work()) loop.handle(loop.draw_frame());
    exit_code = loop.exit_code();
    save_window_settings(settings_file, loop.view(), window->window(), settings);
  }
  report_x_errors();
  return exit_code;
}

}  // namespace fieldlens::gui
