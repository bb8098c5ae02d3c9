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

// What the window's events since the last frame ask for (the loop clears them).
struct WindowDamage {
  bool dirty = true;    // any event: draw a frame
  bool exposed = true;  // a new size or an expose: the content is lost or new, draw and present all of it
};

class GlfwInput {
 public:
  // Installs the window's size, framebuffer-size, focus, cursor, mouse-button, scroll, key,
  // character and refresh callbacks (and its user pointer); each marks damage(). Asks X once
  // for the starting size, focus and cursor.
  explicit GlfwInput(GLFWwindow* window);
  ~GlfwInput();  // before glfwTerminate: it destroys the cursors
  GlfwInput(const GlfwInput&) = delete;
  GlfwInput& operator=(const GlfwInput&) = delete;

  // In place of ImGui_ImplGlfw_NewFrame(), before ImGui::NewFrame().
  void new_frame();
  // A click came and went within the last frame: one more frame shows the release.
  bool wants_frame() const { return release_pending_; }
  const WindowInput& state() const { return state_; }
  WindowDamage& damage() { return damage_; }

 private:
  static GlfwInput* of(GLFWwindow* window);
  void update_cursor_shape();

  static void mark_dirty(GLFWwindow* window);
  static void mark_exposed(GLFWwindow* window);

  GLFWwindow* window_;
  WindowInput state_;
  WindowDamage damage_;
  std::array<GLFWcursor*, 9> cursors_{};  // per ImGuiMouseCursor; null: the arrow
  int cursor_shown_ = -2;                 // the ImGuiMouseCursor set last (-2: none yet)
  bool release_pending_ = false;
};

}  // namespace fieldlens::gui
