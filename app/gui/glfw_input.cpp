#include "app/gui/glfw_input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "imgui.h"

namespace fieldlens::gui {

GlfwInput::GlfwInput(GLFWwindow* window) : window_(window) {
  static_assert(ImGuiMouseCursor_COUNT == 9);
  glfwGetWindowSize(window, &state_.window_width, &state_.window_height);
  glfwGetFramebufferSize(window, &state_.framebuffer_width, &state_.framebuffer_height);
  state_.focused = glfwGetWindowAttrib(window, GLFW_FOCUSED) != 0;
  state_.cursor_inside = glfwGetWindowAttrib(window, GLFW_HOVERED) != 0;
  glfwGetCursorPos(window, &state_.cursor_x, &state_.cursor_y);

  // As the backend does: X cursor themes may lack some shapes, and GLFW would report each.
  GLFWerrorfun error_callback = glfwSetErrorCallback(nullptr);
  cursors_[ImGuiMouseCursor_Arrow] = glfwCreateStandardCursor(GLFW_ARROW_CURSOR);
  cursors_[ImGuiMouseCursor_TextInput] = glfwCreateStandardCursor(GLFW_IBEAM_CURSOR);
  cursors_[ImGuiMouseCursor_ResizeNS] = glfwCreateStandardCursor(GLFW_VRESIZE_CURSOR);
  cursors_[ImGuiMouseCursor_ResizeEW] = glfwCreateStandardCursor(GLFW_HRESIZE_CURSOR);
  cursors_[ImGuiMouseCursor_Hand] = glfwCreateStandardCursor(GLFW_HAND_CURSOR);
  glfwSetErrorCallback(error_callback);

  glfwSetWindowUserPointer(window, this);
  glfwSetWindowSizeCallback(window, [](GLFWwindow* w, int width, int height) {
    if (GlfwInput* self = of(w)) {
      self->state_.window_width = width;
      self->state_.window_height = height;
      mark_exposed(w);
    }
  });
  glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int width, int height) {
    if (GlfwInput* self = of(w)) {
      self->state_.framebuffer_width = width;
      self->state_.framebuffer_height = height;
      mark_dirty(w);
    }
  });
  glfwSetWindowFocusCallback(window, [](GLFWwindow* w, int focused) {
    if (GlfwInput* self = of(w)) {
      self->state_.focused = focused != 0;
      mark_dirty(w);
    }
  });
  glfwSetCursorEnterCallback(window, [](GLFWwindow* w, int entered) {
    if (GlfwInput* self = of(w)) {
      self->state_.cursor_inside = entered != 0;
      mark_dirty(w);
    }
  });
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
    if (GlfwInput* self = of(w)) {
      self->state_.cursor_x = x;
      self->state_.cursor_y = y;
      mark_dirty(w);
    }
  });
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int) {
    GlfwInput* self = of(w);
    if (!self) return;
    if (button >= 0 && button < kMouseButtons) {
      self->state_.held[button] = action == GLFW_PRESS;
      if (action == GLFW_PRESS) self->state_.pressed[button] = true;
    }
    mark_dirty(w);
  });
  glfwSetWindowRefreshCallback(window, mark_exposed);
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double) { mark_dirty(w); });
  glfwSetKeyCallback(window, [](GLFWwindow* w, int, int, int, int) { mark_dirty(w); });
  glfwSetCharCallback(window, [](GLFWwindow* w, unsigned) { mark_dirty(w); });
}

GlfwInput::~GlfwInput() {
  glfwSetWindowUserPointer(window_, nullptr);  // the callbacks do nothing from here on
  for (GLFWcursor* cursor : cursors_)
    if (cursor) glfwDestroyCursor(cursor);
}

GlfwInput* GlfwInput::of(GLFWwindow* window) { return static_cast<GlfwInput*>(glfwGetWindowUserPointer(window)); }

void GlfwInput::mark_dirty(GLFWwindow* window) {
  if (GlfwInput* self = of(window)) self->damage_.dirty = true;
}

void GlfwInput::mark_exposed(GLFWwindow* window) {
  if (GlfwInput* self = of(window)) self->damage_ = {true, true};
}

void GlfwInput::new_frame() {
  release_pending_ = update_io(state_, glfwGetTime(), ImGui::GetIO());
  update_cursor_shape();
}

// The shape ImGui asked for in the last frame, set only when it changes (the backend sets it
// every frame: XDefineCursor and XFlush).
void GlfwInput::update_cursor_shape() {
  const ImGuiIO& io = ImGui::GetIO();
  if ((io.ConfigFlags & ImGuiConfigFlags_NoMouseCursorChange) || glfwGetInputMode(window_, GLFW_CURSOR) == GLFW_CURSOR_DISABLED)
    return;
  const int wanted = io.MouseDrawCursor ? ImGuiMouseCursor_None : ImGui::GetMouseCursor();
  if (wanted == cursor_shown_) return;
  cursor_shown_ = wanted;
  if (wanted == ImGuiMouseCursor_None || wanted < 0 || wanted >= static_cast<int>(cursors_.size())) {
    glfwSetInputMode(window_, GLFW_CURSOR, GLFW_CURSOR_HIDDEN);
    return;
  }
  glfwSetCursor(window_, cursors_[wanted] ? cursors_[wanted] : cursors_[ImGuiMouseCursor_Arrow]);
  glfwSetInputMode(window_, GLFW_CURSOR, GLFW_CURSOR_NORMAL);
}

}  // namespace fieldlens::gui
