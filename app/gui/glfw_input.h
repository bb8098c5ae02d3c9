#pragma once
// The window's per-frame ImGui input from GLFW callbacks instead of ImGui_ImplGlfw_NewFrame,
// which asks the X server every frame for the window and framebuffer size, the focus and the
// cursor (a round trip each) and sets the cursor shape (XDefineCursor + XFlush). Here the
// callbacks keep a WindowInput up to date, the frame reads it, and the cursor shape is set
// only when ImGui wants another one. Keys, characters, scrolling and the clipboard stay with
// ImGui's GLFW backend (ImGui_ImplGlfw_InitForOpenGL with its callbacks, made after this
// object so that they chain to these).
#include <array>

#include "app/gui/window_input.h"

struct GLFWwindow;
struct GLFWcursor;

namespace fieldlens::gui {

class GlfwInput {
 public:
  using Hook = void (*)(GLFWwindow*);
  // Installs the window's size, framebuffer-size, focus, cursor and mouse-button callbacks
  // (and its user pointer); `on_input` is called after each of them, `on_resize` also after a
  // size change. Asks X once for the starting size, focus and cursor.
  GlfwInput(GLFWwindow* window, Hook on_input, Hook on_resize);
  ~GlfwInput();  // before glfwTerminate: it destroys the cursors
  GlfwInput(const GlfwInput&) = delete;
  GlfwInput& operator=(const GlfwInput&) = delete;

  // In place of ImGui_ImplGlfw_NewFrame(), before ImGui::NewFrame().
  void new_frame();
  // A click came and went within the last frame: one more frame shows the release.
  bool wants_frame() const { return release_pending_; }
  const WindowInput& state() const { return state_; }

 private:
  static GlfwInput* of(GLFWwindow* window);
  void update_cursor_shape();

  GLFWwindow* window_;
  Hook on_input_;
  Hook on_resize_;
  WindowInput state_;
  std::array<GLFWcursor*, 9> cursors_{};  // per ImGuiMouseCursor; null: the arrow
  int cursor_shown_ = -2;                 // the ImGuiMouseCursor set last (-2: none yet)
  bool release_pending_ = false;
};

}  // namespace fieldlens::gui
