#pragma once
// The GLFW window with its GL context current and its input bound. The context is our own GLX
// one on a window made without (app/gui/glx_context.h: 50-80 ms less of the main thread's CPU
// at launch), else, when that cannot be made or LaunchTuning::own_glx_context is off, GLFW's
// on a window made again with it. The input (GlfwInput, then ImGui's GLFW backend chained to
// it) is bound before the GL context where the window is made without one, so ImGui loads its
// cursors while Mesa may still load on its own thread.
#include <memory>
#include <optional>
#include <string>

#include "app/gui/driver_preload.h"
#include "app/gui/glfw_input.h"
#include "app/gui/glx_context.h"
#include "app/gui/launch_trace.h"
#include "app/gui/launch_tuning.h"
#include "app/gui/shared_buffer_prefault.h"

struct GLFWwindow;

namespace fieldlens::gui {

class GlWindow {
 public:
  // nullptr when no window could be made (GLFW reports why through its error callback).
  // Waits for `driver_preload` before the first GL call.
  static std::unique_ptr<GlWindow> open(int width, int height, const LaunchTuning& tuning,
                                        DriverPreload& driver_preload, const LaunchTrace& trace);
  ~GlWindow();  // ImGui's GLFW backend, the input, the context, the window
  GlWindow(const GlWindow&) = delete;
  GlWindow& operator=(const GlWindow&) = delete;

  GLFWwindow* window() const { return window_; }
  const GlxContext* glx() const { return glx_.get(); }  // null: GLFW's context
  GlfwInput& input() { return *input_; }
  // F11: the primary monitor's whole screen, and back to the window's last place and size.
  void toggle_full_screen();

 private:
  GlWindow() = default;
  bool make_without_context(int width, int height, DriverPreload& driver_preload, const LaunchTrace& trace);
  bool make_with_glfw_context(int width, int height);
  void bind_input();
  void unbind_input();

  GLFWwindow* window_ = nullptr;
  std::unique_ptr<GlxContext> glx_;
  std::unique_ptr<GlfwInput> input_;
  std::optional<SharedBufferPrefault> prefault_;
  int windowed_x_ = 0, windowed_y_ = 0, windowed_width_ = 1280, windowed_height_ = 800;  // before full screen
};

}  // namespace fieldlens::gui
