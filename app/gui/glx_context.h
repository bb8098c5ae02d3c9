#pragma once
// The window's OpenGL 3.3 core context, made with GLX on a window GLFW created without one
// (GLFW_NO_API). GLFW's own GLX path reads 13 attributes of every framebuffer config the
// server offers (840 under Xvfb), each through GLVND with a getpid system call: 50-80 ms of
// the main thread's CPU at launch. Here glXChooseFBConfig filters them and only the window's
// own visual is looked for (94444cc:BENCHMARKS.md "App: launch").
#include <memory>
#include <string>

struct GLFWwindow;

namespace fieldlens::gui {

class GlxContext {
 public:
  // nullptr and `error` when the display has no GLX 1.3, no config for the window's visual
  // or no 3.3 core context: the caller then lets GLFW make the context.
  static std::unique_ptr<GlxContext> create(GLFWwindow* window, std::string& error);
  ~GlxContext();
  GlxContext(const GlxContext&) = delete;
  GlxContext& operator=(const GlxContext&) = delete;

  void make_current() const;
  void swap_buffers() const;
  // GLX_EXT_swap_control, else GLX_MESA_swap_control, as glfwSwapInterval does; neither under Xvfb.
  void set_swap_interval(int interval) const;
  bool has_extension(const char* name) const;  // a GLX extension of this display's screen
  void (*proc_address(const char* name) const)();

  void* display() const { return display_; }          // Display*
  unsigned long drawable() const { return drawable_; }  // the GLXWindow

 private:
  GlxContext() = default;
  void* display_ = nullptr;
  int screen_ = 0;
  void* context_ = nullptr;  // GLXContext
  unsigned long drawable_ = 0;
};

}  // namespace fieldlens::gui
