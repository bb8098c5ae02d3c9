#include "app/gui/window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>
#include <mutex>

#include <sys/resource.h>
#include <unistd.h>

#include "imgui.h"
#include "backends/imgui_impl_glfw.h"
#include "backends/imgui_impl_opengl3.h"

#include "app/gui/compose_cache.h"
#include "app/gui/driver_preload.h"
#include "app/gui/game_session.h"
#include "app/gui/glfw_input.h"
#include "app/gui/glx_context.h"
#include "app/gui/scene_requests.h"
#include "app/gui/server_apply.h"
#include "app/gui/settings.h"
#include "app/gui/shared_buffer_prefault.h"
#include "app/gui/view_trace.h"
#include "app/gui/window_present.h"
#include "app/gui/x_error_handler.h"
#include "app/headless/image.h"
#include "app/frame/frame.h"
#include "app/render/partial_frame.h"
#include "app/render/field_layers.h"
#include "app/render/gl.h"
#include "app/view/decision_strip_owner.h"
#include "app/view/playback.h"
#include "monitor/monitor_commands.h"

namespace fieldlens::gui {
namespace {

// F11: the primary monitor's whole screen, and back to the window's last place and size.
void toggle_full_screen(GLFWwindow* window) {
  static int x = 0, y = 0, width = 1280, height = 800;
  if (glfwGetWindowMonitor(window)) {
    glfwSetWindowMonitor(window, nullptr, x, y, width, height, GLFW_DONT_CARE);
    return;
  }
  GLFWmonitor* monitor = glfwGetPrimaryMonitor();
  const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
  if (!mode) return;
  glfwGetWindowPos(window, &x, &y);
  glfwGetWindowSize(window, &width, &height);
  glfwSetWindowMonitor(window, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
}

// Milliseconds since this process was started (exec included), from /proc/self/stat's
// starttime and CLOCK_BOOTTIME: the launch-time benchmark.
double ms_since_process_start() {
  std::FILE* f = std::fopen("/proc/self/stat", "r");
  if (!f) return -1;
  char buf[1024] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  const char* p = std::strrchr(buf, ')');  // the command name may hold spaces
  if (!p || n == 0) return -1;
  unsigned long long start_ticks = 0;
  int field = 2;
  for (const char* q = p + 1; *q && field < 22; ++q)
    if (*q == ' ' && ++field == 22) start_ticks = std::strtoull(q + 1, nullptr, 10);
  timespec now{};
  clock_gettime(CLOCK_BOOTTIME, &now);
  const double hz = static_cast<double>(sysconf(_SC_CLK_TCK));
  return (static_cast<double>(now.tv_sec) + now.tv_nsec * 1e-9 - static_cast<double>(start_ticks) / hz) * 1000.0;
}

// One line of the launch trace: wall ms since exec and this thread's CPU ms so far (`thread`
// names the calling thread).
// Also how long this thread was ready to run but had no core (the 2nd field of
// /proc/thread-self/schedstat): wall minus CPU minus that is time spent blocked (X replies).
void trace(bool on, const char* what, const char* thread = "main thread") {
  if (!on) return;
  timespec cpu{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu);
  unsigned long long run_ns = 0, wait_ns = 0;
  if (std::FILE* f = std::fopen("/proc/thread-self/schedstat", "r")) {
    if (std::fscanf(f, "%llu %llu", &run_ns, &wait_ns) != 2) wait_ns = 0;
    std::fclose(f);
  }
  std::fprintf(stderr, "startup: %s at %.0f ms (%s CPU %.0f ms, waiting for a core %.0f ms)\n", what,
               ms_since_process_start(), thread, static_cast<double>(cpu.tv_sec) * 1000.0 + cpu.tv_nsec * 1e-6,
               static_cast<double>(wait_ns) * 1e-6);
}

// Wakes the loop from another thread (the log loader when it is done), so the whole log is
// drawn at once instead of at the loop's next 50 ms look; armed only between glfwInit and
// glfwTerminate, as glfwPostEmptyEvent needs.
class LoopWaker {
 public:
  void arm(bool on) {
    std::lock_guard lock(mutex_);
    armed_ = on;
  }
  void wake() {
    std::lock_guard lock(mutex_);
    if (armed_) glfwPostEmptyEvent();
  }

 private:
  std::mutex mutex_;
  bool armed_ = false;
};

bool g_dirty = true;  // set by any GLFW event; the loop redraws and clears it

void mark_dirty(GLFWwindow*) { g_dirty = true; }
bool g_exposed = true;  // the window's content was lost or is new: draw and present all of it

headless::Image read_back_buffer(int w, int h) {
  headless::Image image;
  image.width = w;
  image.height = h;
  image.rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  glReadBuffer(GL_BACK);  // before the swap: GL_FRONT reads white on Xvfb (toolchain.md)
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < h / 2; ++y) {
    auto* a = image.rgba.data() + static_cast<std::size_t>(y) * row;
    auto* b = image.rgba.data() + static_cast<std::size_t>(h - 1 - y) * row;
    std::copy(a, a + row, tmp.data());
    std::copy(b, b + row, a);
    std::copy(tmp.data(), tmp.data() + row, b);
  }
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

}  // namespace

int run_window(const WindowOptions& options) {
  glfwSetErrorCallback([](int code, const char* text) { std::fprintf(stderr, "fieldlens: GLFW 0x%x: %s\n", code, text); });
  trace(options.tuning.trace_startup, "run_window");
  const LaunchTuning& tuning = options.tuning;  // malloc's settings: main applied them before any thread
  DriverPreload driver_preload(tuning.driver_preload);  // Mesa and LLVM load on their own thread
  std::string warning;
  const auto settings_file = settings_path();
  Settings settings = load_settings(settings_file, &warning);
  if (!warning.empty()) std::fprintf(stderr, "fieldlens: %s\n", warning.c_str());

  // The game first: a log starts loading on its own thread before GLFW, X and GL come up
  // (together ~250 ms of this thread's CPU: libGL/LLVM loading, the GLX context, shaders).
  GameSession session;
  const auto waker = std::make_shared<LoopWaker>();
  session.on_loaded([waker, trace_startup = options.tuning.trace_startup] {
    trace(trace_startup, "log loaded", "loader thread");
    waker->wake();
  });
  std::string error;
  if (!options.connect_host.empty()) {
    if (!session.connect(options.connect_host, error, options.monitor_version)) {
      std::fprintf(stderr, "fieldlens: %s\n", error.c_str());
      session.open_sample();
    }
  } else if (!options.log_path.empty()) {
    // One parse thread: the second core is the loader's only while this thread makes the
    // window; helper threads would take turns on this thread's core (BENCHMARKS.md "App: launch").
    if (session.open_log(options.log_path, error, 1)) {
      add_recent(settings, options.log_path);
    } else {
      std::fprintf(stderr, "fieldlens: %s; showing the sample\n", error.c_str());
      session.open_sample();
    }
  } else {
    session.open_sample();
  }
  trace(options.tuning.trace_startup, "log loader started");
  // llvmpipe rasterises on this thread instead of handing each frame to its worker threads
  // (read when the GL context is made; a user's own LP_NUM_THREADS wins): the window's
  // playing frames are small, and the hand-offs cost more CPU than they share out
  // (BENCHMARKS.md "App: window CPU, ImGui's X round trips and llvmpipe's threads").
  if (tuning.llvmpipe_one_thread) setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  if (tuning.compose_cache) use_compose_cache();  // glfwInit's X input method reads the compiled Compose table
  if (!glfwInit()) return 1;
  driver_preload.glfw_ready();
  waker->arm(true);
  trace(options.tuning.trace_startup, "glfwInit");
  std::optional<ServerProbe> probe;
  if (options.probe_server && options.connect_host.empty()) probe.emplace();

  // ImGui's own state and its font atlas need neither X nor GL: made while Mesa still loads on
  // its thread (this thread would only wait for it), the backends bind to them afterwards.
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // our own settings file holds what matters
  ImGui::StyleColorsDark();
  {
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);  // baked here, uploaded by the GL backend
  }
  trace(options.tuning.trace_startup, "ImGui context and font atlas");

  // The window's input: our callbacks first (the ImGui backend chains to them); size, focus,
  // cursor and mouse buttons kept by GlfwInput for the frames (no X round trips). Bound before
  // the GL context where the window is made without one (ImGui's GLFW backend loads its
  // cursors meanwhile), and again if GLFW has to make another window with its own context.
  std::unique_ptr<GlfwInput> input;
  const auto bind_input = [&input](GLFWwindow* target) {
    glfwSetWindowRefreshCallback(target, [](GLFWwindow* w) {
      g_exposed = true;
      mark_dirty(w);
    });
    input = std::make_unique<GlfwInput>(target, mark_dirty, [](GLFWwindow*) { g_exposed = true; });
    glfwSetScrollCallback(target, [](GLFWwindow* w, double, double) { mark_dirty(w); });
    glfwSetKeyCallback(target, [](GLFWwindow* w, int, int, int, int) { mark_dirty(w); });
    glfwSetCharCallback(target, [](GLFWwindow* w, unsigned) { mark_dirty(w); });
    ImGui_ImplGlfw_InitForOpenGL(target, true);
  };
  const auto unbind_input = [&input] {
    ImGui_ImplGlfw_Shutdown();
    input.reset();
  };

  // The GL context: our own GLX one on a window made without (app/gui/glx_context.h: 50-80 ms
  // less of this thread's CPU), else GLFW's (LaunchTuning::own_glx_context off asks for GLFW's).
  std::unique_ptr<GlxContext> glx;
  GLFWwindow* window = nullptr;
  if (tuning.own_glx_context) {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    window = glfwCreateWindow(settings.window_width, settings.window_height, "fieldlens", nullptr, nullptr);
    glfwDefaultWindowHints();
    if (window) bind_input(window);
    trace(options.tuning.trace_startup, "glfwCreateWindow and its input");
    driver_preload.wait();
    trace(options.tuning.trace_startup, "Mesa driver loaded");
    if (window) glx = GlxContext::create(window, error);
    if (window && !glx) {
      if (options.tuning.trace_startup) std::fprintf(stderr, "startup: %s; GLFW makes the context\n", error.c_str());
      unbind_input();
      glfwDestroyWindow(window);
      window = nullptr;
    }
  }
  if (!glx) {
    driver_preload.wait();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GL_TRUE);
    window = glfwCreateWindow(settings.window_width, settings.window_height, "fieldlens", nullptr, nullptr);
    if (window) bind_input(window);
  }
  trace(options.tuning.trace_startup, glx ? "GLX context" : "glfwCreateWindow with its context");
  if (!window) {
    ImGui::DestroyContext();
    waker->arm(false);
    glfwTerminate();
    return 1;
  }
  if (glx) {
    glx->make_current();
    glx->set_swap_interval(1);
  } else {
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
  }
  trace(options.tuning.trace_startup, "context made current");
  std::optional<SharedBufferPrefault> prefault;
  if (glx && tuning.shm_prefault) prefault.emplace();  // the back buffer's pages, meanwhile
  if (options.tuning.trace_startup) std::fprintf(stderr, "startup: window and GL context at %.0f ms\n", ms_since_process_start());
  ImGui_ImplOpenGL3_Init("#version 330 core");
  trace(options.tuning.trace_startup, "ImGui init");

  int exit_code = 0;
  {

    frame::Frame renderer;
    // Measured under Xvfb/GLX: blitting the cached pitch into the back buffer costs ~1.5-2 ms
    // of CPU a frame more than drawing it (BENCHMARKS.md "App: frames").
    renderer.use_static_field_cache(false);
    // Redraw and present only what changed (BENCHMARKS.md "App: window CPU, redraw only what
    // changed"); LaunchTuning::partial_redraw off swaps whole frames as before.
    WindowPresent present(glx.get(), window, tuning.partial_redraw);
    render::PartialRedraw partial;
    partial.set_enabled(present.partial());
    view::ViewState view;
    view.show_stamina = settings.show_stamina;
    view.show_inspector = settings.show_inspector;
    view.overlays = settings.overlays;
    view.params.d_unit = settings.d_unit;
    view.overlay_options = settings.overlay_options;
    view.show_model_panel = settings.show_model_panel;
    view.playing = options.tuning.autoplay;
    bool traced_first = false, traced_loaded = false;
    ViewTrace view_trace(options.tuning.trace_view);
    view::FrameStatus status;
    std::size_t seen_revision = static_cast<std::size_t>(-1);
    view::DecisionStripOwner decisions;  // the strip's series, in step with the timeline and the model
    int settle_frames = 3;  // ImGui needs a frame or two after a change to settle
    int frames = 0;
    auto last = std::chrono::steady_clock::now();
    while (!glfwWindowShouldClose(window)) {
      // Wait: forever-ish when idle (0 % CPU), until the next show while playing, short
      // while live or loading (new shows arrive without events).
      double timeout = 0.5;
      if (const auto next = view::seconds_to_next_show(view)) timeout = *next;
      const bool strip_filling = decisions.filling(session.source().size());
      if (session.live() || session.loading() || strip_filling || (probe && !probe->done()))
        timeout = std::min(timeout, 0.05);
      if (settle_frames > 0 || options.tuning.exit_after_frames > 0 || input->wants_frame()) timeout = 0;
      // Again and again: GLFW ends each of its own X error grabs (window changes, full screen,
      // some events) with Xlib's handler, which exits (app/gui/x_error_handler.h).
      catch_x_errors();
      glfwWaitEventsTimeout(timeout);
      catch_x_errors();
      report_x_errors();

      const auto now = std::chrono::steady_clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      last = now;
      bool redraw = g_dirty || settle_frames > 0 || options.tuning.exit_after_frames > 0 || input->wants_frame();
      if (view::advance_playback(view, dt, session.source().size())) redraw = true;
      if (session.source().revision() != seen_revision) {
        seen_revision = session.source().revision();
        redraw = true;
      }
      // Held while a log loads: resumed once the whole log is on screen (launch time).
      if (decisions.update(session.shared_timeline(), view, session.loading())) redraw = true;
      if (probe && !probe->done()) {
        if (probe->poll()) redraw = true;
        status.server_offer = probe->poll();
      }
      const std::string live_status = session.status_line();
      if (live_status != status.live_status) redraw = true;
      if (auto e = session.take_error()) {
        std::fprintf(stderr, "fieldlens: %s\n", e->c_str());
        redraw = true;
      }
      if (!redraw) continue;
      g_dirty = false;
      if (settle_frames > 0) --settle_frames;

      const bool drawing_whole_log = !session.loading() && session.source().size() > 0;
      session.sync_recording();
      status.recording = session.recording();
      status.live = session.live();
      status.live_status = live_status;
      status.source_label = session.label();
      status.recent_files = settings.recent_files;
      status.decisions = decisions.series();
      if (std::string reply = take_reply_line(session); !reply.empty()) status.server_reply = std::move(reply);

      ImGui_ImplOpenGL3_NewFrame();
      if (frames == 0) trace(options.tuning.trace_startup, "ImGui shaders and font atlas");
      input->new_frame();  // in place of ImGui_ImplGlfw_NewFrame()
      ImGui::NewFrame();
      const view::UiRequests requests = renderer.draw(view, session.source(), status);
      ImGui::Render();
      view_trace.after_frame(view, renderer.field_viewport());
      if (frames == 0) trace(options.tuning.trace_startup, "first frame built");
      // The framebuffer size as GLFW's callbacks last reported it (no X round trip)
      const int fb_w = input->state().framebuffer_width;
      const int fb_h = input->state().framebuffer_height;
      const PresentPlan plan = present.begin_frame({fb_w, fb_h}, g_exposed);
      const std::vector<render::PixelRect> nothing_drawn;
      glViewport(0, 0, fb_w, fb_h);
      const std::vector<render::PixelRect>& drawn =
          plan.draw ? partial.draw(*ImGui::GetDrawData(), renderer.field(), fb_w, fb_h, plan.full) : nothing_drawn;
      const bool was_exposed = g_exposed;
      if (plan.draw) g_exposed = false;
      ++frames;
      const bool last_frame = options.tuning.exit_after_frames > 0 && frames >= options.tuning.exit_after_frames;
      std::optional<std::string> shot = requests.save_screenshot;
      if (last_frame && !options.tuning.screenshot_at_exit.empty()) shot = options.tuning.screenshot_at_exit;
      if (shot && !plan.draw) {
        std::fprintf(stderr, "fieldlens: no screenshot: the window has no pixels\n");
      } else if (shot) {
        if (headless::write_png(*shot, read_back_buffer(fb_w, fb_h), error))
          std::fprintf(stderr, "fieldlens: saved %s\n", shot->c_str());
        else
          std::fprintf(stderr, "fieldlens: %s\n", error.c_str());
      }
      if (frames == 1) trace(options.tuning.trace_startup, "first frame rendered");
      present.end_frame(plan, drawn, {fb_w, fb_h});
      if (plan.draw && (plan.new_size || was_exposed)) view_trace.presented(fb_w, fb_h);
      if (frames == 1) trace(options.tuning.trace_startup, "first frame swapped");
      if (options.tuning.trace_startup && !traced_first && session.source().size() > 0) {
        glFinish();
        traced_first = true;
        std::fprintf(stderr, "startup: first frame with %zu shows on screen at %.0f ms after exec\n",
                     session.source().size(), ms_since_process_start());
      }
      if (options.tuning.trace_startup && drawing_whole_log && !traced_loaded) {
        glFinish();
        traced_loaded = true;
        rusage self{};
        getrusage(RUSAGE_SELF, &self);
        const double cpu_ms = (self.ru_utime.tv_sec + self.ru_stime.tv_sec) * 1e3 + (self.ru_utime.tv_usec + self.ru_stime.tv_usec) * 1e-3;
        std::fprintf(stderr, "startup: whole log (%zu shows) loaded and on screen at %.0f ms after exec (process CPU %.0f ms)\n",
                     session.source().size(), ms_since_process_start(), cpu_ms);
      }
      if (drawing_whole_log) decisions.resume();
      if (options.tuning.exit_when_loaded && drawing_whole_log) glfwSetWindowShouldClose(window, GLFW_TRUE);
      if (renderer.view_changed() || requests.any()) settle_frames = std::max(settle_frames, 2);

      if (requests.open_path) {
        if (session.open_log(*requests.open_path, error)) {
          add_recent(settings, *requests.open_path);
          view.current = 0;
          view.playing = false;
          forget_what_if(view);
        } else {
          std::fprintf(stderr, "fieldlens: %s\n", error.c_str());
        }
      }
      if (requests.connect && !session.connect(options.connect_host.empty() ? "127.0.0.1:6000" : options.connect_host, error,
                                               options.monitor_version))
        std::fprintf(stderr, "fieldlens: %s\n", error.c_str());
      if (requests.connect) {
        view.follow_live = true;
        if (session.live()) forget_what_if(view);
      }
      const auto report = [](const std::string& message) {
        if (!message.empty()) std::fprintf(stderr, "fieldlens: %s\n", message.c_str());
      };
      if (requests.apply_what_if) {
        status.server_reply = apply_to_server(session, view.what_if.layer(), renderer.world());
        std::fprintf(stderr, "fieldlens: %s\n", status.server_reply.c_str());
      }
      if (requests.open_sandbox) report(open_sandbox(session, view, (*requests.open_sandbox)[0], (*requests.open_sandbox)[1]));
      if (requests.open_scene) report(open_scene(session, view, *requests.open_scene));
      if (requests.save_scene) {
        const std::string e = save_scene(session, view, *requests.save_scene);
        report(e.empty() ? "saved scene " + *requests.save_scene : e);
      }
      if (requests.disconnect) session.disconnect();
      if (requests.kick_off) session.send(monitor::format_dispstart());
      if (requests.drop_ball && session.source().size() > 0) {
        const model::Vec2 b = renderer.world().ball.position;
        if (auto cmd = monitor::format_drop_ball(b.x(), b.y())) session.send(*cmd);
      }
      if (requests.toggle_record) {
        if (session.recording()) {
          session.stop_recording();
        } else {
          char name[64];
          const std::time_t t = std::time(nullptr);
          std::strftime(name, sizeof name, "fieldlens-%Y%m%d-%H%M%S.rcg.gz", std::localtime(&t));
          if (session.start_recording(name, error)) std::fprintf(stderr, "fieldlens: recording to %s\n", name);
          else std::fprintf(stderr, "fieldlens: %s\n", error.c_str());
        }
      }
      if (requests.toggle_full_screen) toggle_full_screen(window);
      if (requests.quit || last_frame) glfwSetWindowShouldClose(window, GLFW_TRUE);
    }
    int w = 0, h = 0;
    glfwGetWindowSize(window, &w, &h);
    if (w > 0 && h > 0) {
      settings.window_width = w;
      settings.window_height = h;
    }
    settings.show_stamina = view.show_stamina;
    settings.show_inspector = view.show_inspector;
    settings.overlays = view.overlays;
    settings.d_unit = view.params.d_unit;
    settings.overlay_options = view.overlay_options;
    settings.show_model_panel = view.show_model_panel;
    if (!save_settings(settings_file, settings, &error)) std::fprintf(stderr, "fieldlens: %s\n", error.c_str());
  }
  report_x_errors();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  input.reset();
  glx.reset();
  glfwDestroyWindow(window);
  waker->arm(false);
  glfwTerminate();
  return exit_code;
}

}  // namespace fieldlens::gui
