#pragma once
// Presents the window's frames: only the rectangles that changed where GLX_MESA_copy_sub_buffer
// is there and wanted, whole swaps otherwise and around size changes (app/gui/present_plan.h).
#include <vector>

#include "app/gui/present_plan.h"
#include "app/gui/sub_buffer_present.h"
#include "app/render/dirty_region.h"

struct GLFWwindow;

namespace fieldlens::gui {

class GlxContext;

class WindowPresent {
 public:
  // With the window's context current: `glx` when it is our own GLX one, else GLFW's.
  WindowPresent(const GlxContext* glx, GLFWwindow* window, bool partial_wanted);
  // Whether frames are presented in part (then the back buffer must keep the last frame).
  bool partial() const { return partial_; }
  // Before a frame of `size` is drawn: how to draw it. Swaps first when the driver has to take
  // a new size (it shows the last frame again).
  PresentPlan begin_frame(FramebufferSize size, bool exposed);
  // After it is drawn: presents it (`drawn`: the rectangles drawn, framebuffer pixels).
  void end_frame(const PresentPlan& plan, const std::vector<render::PixelRect>& drawn, FramebufferSize size);

 private:
  void swap() const;

  const GlxContext* glx_;
  GLFWwindow* window_;
  SubBufferPresent sub_buffer_;
  bool partial_;
  LastPresent last_;
};

}  // namespace fieldlens::gui
