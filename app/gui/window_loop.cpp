#include "app/gui/window_loop.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>

#include "imgui.h"
#include "backends/imgui_impl_opengl3.h"

#include "app/gui/analysis_requests.h"
#include "app/gui/request_dispatch.h"
#include "app/gui/scene_requests.h"
#include "app/gui/screenshot.h"
#include "app/gui/server_apply.h"
#include "app/gui/x_error_handler.h"
#include "app/render/gl.h"
#include "app/view/playback.h"

namespace fieldlens::gui {

WindowLoop::WindowLoop(const WindowOptions& options, GameSession& session, Settings& settings, GlWindow& window,
                       LaunchTrace& trace)
    : options_(options),
      session_(session),
      settings_(settings),
      window_(window),
      trace_(trace),
      present_(window.glx(), window.window(), options.tuning.partial_redraw),
      view_trace_(options.tuning.trace_view) {
  // Measured under Xvfb/GLX: blitting the cached pitch into the back buffer costs ~1.5-2 ms
  // of CPU a frame more than drawing it (94444cc:BENCHMARKS.md "App: frames").
  frame_.use_static_field_cache(false);
  // Redraw only what changed where the presenter can show only that (94444cc:BENCHMARKS.md "App:
  // window CPU, redraw only what changed").
  partial_.set_enabled(present_.partial());
  frame_.use_cpu_control_field(options.tuning.cpu_control_field);
  apply_settings(settings, view_);
  view_.xg_model = options.xg_model;
  view_.playing = options.tuning.autoplay;
  if (options.probe_server && options.connect_host.empty()) probe_.emplace();
  if (!options.agent_logs.empty()) agent_.open(options.agent_logs);
}

bool WindowLoop::closing() const { return glfwWindowShouldClose(window_.window()); }

double WindowLoop::wait_timeout() const {
  double timeout = 0.5;
  if (const auto next = view::seconds_to_next_show(view_)) timeout = *next;
  if (session_.live() || session_.loading() || decisions_.filling(session_.source().size()) || analysis_.running() ||
      (probe_ && !probe_->done()) || agent_.busy())
    timeout = std::min(timeout, 0.05);
  if (settle_frames_ > 0 || options_.tuning.exit_after_frames > 0 || window_.input().wants_frame()) timeout = 0;
  return timeout;
}

bool WindowLoop::wait_for_work() {
  // Again and again: GLFW ends each of its own X error grabs (window changes, full screen,
  // some events) with Xlib's handler, which exits (app/gui/x_error_handler.h).
  catch_x_errors();
  glfwWaitEventsTimeout(wait_timeout());
  catch_x_errors();
  report_x_errors();
  const auto now = std::chrono::steady_clock::now();
  const double dt = std::chrono::duration<double>(now - last_wake_).count();
  last_wake_ = now;
  if (!something_changed(dt)) return false;
  window_.input().damage().dirty = false;
  if (settle_frames_ > 0) --settle_frames_;
  return true;
}

// Everything is looked at (each may have news to take), then whether any of it changed.
bool WindowLoop::something_changed(double dt) {
  bool changed = window_.input().damage().dirty || settle_frames_ > 0 || options_.tuning.exit_after_frames > 0 ||
                 window_.input().wants_frame();
  if (view::advance_playback(view_, dt, session_.source().size())) changed = true;
  if (session_.source().revision() != seen_revision_) {
    seen_revision_ = session_.source().revision();
    changed = true;
  }
  // Held while a log loads: resumed once the whole log is on screen (launch time).
  if (decisions_.update(session_.shared_timeline(), view_, session_.loading())) changed = true;
  // The shots of the whole log once it is in (none of a live game, which is still growing).
  if (analysis_.update(session_.shared_timeline(), session_.label(), view_.params.d_unit,
                       session_.loading() || session_.live()))
    changed = true;
  if (carry_out_pending_jump(pending_jump_, session_, view_)) changed = true;
  const auto debug_store = session_.debug_store();
  if (agent_.set_live(debug_store, debug_store ? debug_store->counts().accepted : 0)) changed = true;
  if (agent_.update(session_.shared_timeline(), session_.label(), session_.loading(), view_)) changed = true;
  if (probe_ && !probe_->done()) {
    status_.server_offer = probe_->poll();
    if (status_.server_offer) changed = true;
  }
  if (session_.follow_new_game()) {  // the server started a new game: the live view moves on
    forget_what_if(view_);
    changed = true;
  }
  live_status_ = session_.status_line();
  if (live_status_ != status_.live_status) changed = true;
  if (auto e = session_.take_error()) {
    std::fprintf(stderr, "fieldlens: %s\n", e->c_str());
    changed = true;
  }
  return changed;
}

void WindowLoop::update_status() {
  session_.sync_recording();
  status_.recording = session_.recording();
  status_.live = session_.live();
  status_.live_status = live_status_;
  status_.source_label = session_.label();
  status_.recent_files = settings_.recent_files;
  status_.earlier_games = session_.earlier_games();
  status_.shown_earlier_game = session_.shown_earlier_game();
  status_.can_go_back_to_live = session_.connected() && !session_.live();
  status_.decisions = decisions_.series();
  status_.analysis = &analysis_;
  agent_.fill(status_);
  if (std::string reply = take_reply_line(session_); !reply.empty()) status_.server_reply = std::move(reply);
  if (std::string calls = referee_.take_line(session_); !calls.empty()) status_.server_reply = std::move(calls);
}

view::UiRequests WindowLoop::draw_frame() {
  const bool drawing_whole_log = !session_.loading() && session_.source().size() > 0;
  update_status();
  ImGui_ImplOpenGL3_NewFrame();
  if (frames_ == 0) trace_.step("ImGui shaders and font atlas");
  window_.input().new_frame();  // in place of ImGui_ImplGlfw_NewFrame()
  ImGui::NewFrame();
  const view::UiRequests requests = frame_.draw(view_, session_.source(), status_);
  ImGui::Render();
  view_trace_.after_frame(view_, frame_.field_viewport());
  if (frames_ == 0) trace_.step("first frame built");
  present_frame(requests);
  if (frames_ == 1) trace_.step("first frame swapped");
  trace_.presented(session_.source().size(), drawing_whole_log);
  if (drawing_whole_log) decisions_.resume();
  if (options_.tuning.exit_when_loaded && drawing_whole_log) glfwSetWindowShouldClose(window_.window(), GLFW_TRUE);
  if (frame_.view_changed() || requests.any()) settle_frames_ = std::max(settle_frames_, 2);
  return requests;
}

// The framebuffer size as GLFW's callbacks last reported it (no X round trip).
void WindowLoop::present_frame(const view::UiRequests& requests) {
  const int fb_w = window_.input().state().framebuffer_width;
  const int fb_h = window_.input().state().framebuffer_height;
  WindowDamage& damage = window_.input().damage();
  const PresentPlan plan = present_.begin_frame({fb_w, fb_h}, damage.exposed);
  std::vector<render::PixelRect> drawn;
  glViewport(0, 0, fb_w, fb_h);
  if (plan.draw) drawn = partial_.draw(*ImGui::GetDrawData(), frame_.field(), fb_w, fb_h, plan.full);
  const bool was_exposed = damage.exposed;
  if (plan.draw) damage.exposed = false;
  ++frames_;
  last_frame_ = options_.tuning.exit_after_frames > 0 && frames_ >= options_.tuning.exit_after_frames;
  const bool exit_shot = last_frame_ && !options_.tuning.screenshot_at_exit.empty();
  if (exit_shot) save_screenshot(options_.tuning.screenshot_at_exit, plan.draw, fb_w, fb_h, true);
  else if (requests.save_screenshot) save_screenshot(*requests.save_screenshot, plan.draw, fb_w, fb_h, false);
  if (frames_ == 1) trace_.step("first frame rendered");
  present_.end_frame(plan, drawn, {fb_w, fb_h});
  if (plan.draw && (plan.new_size || was_exposed)) view_trace_.presented(fb_w, fb_h);
  // ImGui lays a window out with the content size it measured the frame before: at a new size
  // (after a 1x1 one, text wrapped a letter a line) the side panel's scrollbar is right only
  // from the next frame, which an idle, paused window would otherwise never draw.
  if (plan.draw && plan.new_size) settle_frames_ = std::max(settle_frames_, 2);
}

void WindowLoop::save_screenshot(const std::string& path, bool has_pixels, int width, int height, bool at_exit) {
  std::string error = "no screenshot: the window has no pixels";
  if (has_pixels && save_back_buffer(path, width, height, error)) {
    std::fprintf(stderr, "fieldlens: saved %s\n", path.c_str());
    return;
  }
  std::fprintf(stderr, "fieldlens: %s\n", error.c_str());
  if (at_exit) exit_code_ = kWindowHookFailed;
}

void WindowLoop::handle(const view::UiRequests& requests) {
  RequestTargets targets{session_, view_, settings_, status_, frame_.world(),
                         options_.connect_host.empty() ? "127.0.0.1:6000" : options_.connect_host,
                         options_.monitor_version, &referee_};
  dispatch_requests(requests, targets);
  dispatch_analysis_requests(requests, targets, {analysis_, pending_jump_});
  if (requests.open_agent_logs) agent_.open(*requests.open_agent_logs);
  if (requests.toggle_full_screen) window_.toggle_full_screen();
  if (requests.quit || last_frame_) glfwSetWindowShouldClose(window_.window(), GLFW_TRUE);
}

}  // namespace fieldlens::gui
