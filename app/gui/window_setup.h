#pragma once
// The window's process-level setup as objects that undo themselves, declared in this order in
// run_window so they go in the reverse one: GLFW, ImGui's context, then (gl_window.h) the
// window with its GL context, then ImGui's OpenGL backend.
#include <memory>
#include <mutex>


namespace fieldlens::gui {

// Wakes the loop from another thread (the log loader when it is done), so the whole log is
// drawn at once instead of at the loop's next 50 ms look; armed only between glfwInit and
// glfwTerminate, as glfwPostEmptyEvent needs.
class LoopWaker {
 public:
  void arm(bool on);
  void wake();

 private:
  std::mutex mutex_;
  bool armed_ = false;
};

// glfwInit to glfwTerminate; arms `waker` in between.
class GlfwLibrary {
 public:
  explicit GlfwLibrary(std::shared_ptr<LoopWaker> waker);
  ~GlfwLibrary();
  GlfwLibrary(const GlfwLibrary&) = delete;
  GlfwLibrary& operator=(const GlfwLibrary&) = delete;
  bool ok() const { return ok_; }

 private:
  std::shared_ptr<LoopWaker> waker_;
  bool ok_ = false;
};

// ImGui's context and its font atlas, baked here: they need neither X nor GL, so they are made
// while Mesa still loads on its thread (this thread would only wait for it).
class ImGuiSession {
 public:
  ImGuiSession();
  ~ImGuiSession();
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;
};

// ImGui's OpenGL 3 backend, with the window's context current.
class ImGuiGlBackend {
 public:
  ImGuiGlBackend();
  ~ImGuiGlBackend();
  ImGuiGlBackend(const ImGuiGlBackend&) = delete;
  ImGuiGlBackend& operator=(const ImGuiGlBackend&) = delete;
  bool ok() const { return ok_; }

 private:
  bool ok_ = false;
};

}  // namespace fieldlens::gui
