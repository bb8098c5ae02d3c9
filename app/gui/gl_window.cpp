#include "app/gui/gl_window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>

#include "backends/imgui_impl_glfw.h"

namespace fieldlens::gui {

std::unique_ptr<GlWindow> GlWindow::open(int width, int height, const LaunchTuning& tuning,
                                         DriverPreload& driver_preload, const LaunchTrace& trace) {
  std::unique_ptr<GlWindow> w(new GlWindow);
  if (!(tuning.own_glx_context && w->make_without_context(width, height, driver_preload, trace))) {
    driver_preload.wait();
    if (!w->make_with_glfw_context(width, height)) return nullptr;
  }
  trace.step(w->glx_ ? "GLX context" : "glfwCreateWindow with its context");
  if (w->glx_) {
    w->glx_->make_current();
    w->glx_->set_swap_interval(1);
  } else {
    glfwMakeContextCurrent(w->window_);
    glfwSwapInterval(1);
  }
  trace.step("context made current");
  if (w->glx_ && tuning.shm_prefault) w->prefault_.emplace();  // the back buffer's pages, meanwhile
  if (trace.on()) {
    char line[64];
    std::snprintf(line, sizeof line, "window and GL context at %.0f ms", ms_since_process_start());
    trace.note(line);
  }
  return w;
}

bool GlWindow::make_without_context(int width, int height, DriverPreload& driver_preload, const LaunchTrace& trace) {
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  window_ = glfwCreateWindow(width, height, "fieldlens", nullptr, nullptr);
  glfwDefaultWindowHints();
  if (window_) bind_input();
  trace.step("glfwCreateWindow and its input");
  driver_preload.wait();
  trace.step("Mesa driver loaded");
  if (!window_) return false;
  std::string error;
  glx_ = GlxContext::create(window_, error);
  if (glx_) return true;
  trace.note(error + "; GLFW makes the context");
  unbind_input();
  glfwDestroyWindow(window_);
  window_ = nullptr;
  return false;
}

bool GlWindow::make_with_glfw_context(int width, int height) {
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, "fieldlens", nullptr, nullptr);
  if (window_) bind_input();
  return window_ != nullptr;
}

// Our callbacks first: ImGui's backend chains to them.
void GlWindow::bind_input() {
  input_ = std::make_unique<GlfwInput>(window_);
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
}

void GlWindow::unbind_input() {
  ImGui_ImplGlfw_Shutdown();
  input_.reset();
}

GlWindow::~GlWindow() {
  prefault_.reset();
  if (input_) unbind_input();
  glx_.reset();
  if (window_) glfwDestroyWindow(window_);
}

void GlWindow::toggle_full_screen() {
  if (glfwGetWindowMonitor(window_)) {
    glfwSetWindowMonitor(window_, nullptr, windowed_x_, windowed_y_, windowed_width_, windowed_height_, GLFW_DONT_CARE);
    return;
  }
  GLFWmonitor* monitor = glfwGetPrimaryMonitor();
  const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
  if (!mode) return;
  glfwGetWindowPos(window_, &windowed_x_, &windowed_y_);
  glfwGetWindowSize(window_, &windowed_width_, &windowed_height_);
  glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
}

}  // namespace fieldlens::gui
