#pragma once
// Presents only some rectangles of the window's back buffer (GLX_MESA_copy_sub_buffer) and
// keeps the back buffer as it is, so the next frame can draw over it only where it changed.
// Without the extension (not GLX, not Mesa) the window swaps whole frames.
#include <vector>

#include "app/render/dirty_region.h"

struct GLFWwindow;

namespace fieldlens::gui {

class GlxContext;

class SubBufferPresent {
 public:
  // Needs `window`'s context current.
  explicit SubBufferPresent(GLFWwindow* window);
  // The same for the window's own GLX context (GlxContext).
  explicit SubBufferPresent(const GlxContext& context);
  bool available() const { return copy_ != nullptr; }
  // Copies `rects` (framebuffer pixels, top-left origin) to the screen, as their bounding box
  // cut to the framebuffer, whose size must be the driver's (app/gui/present_plan.h).
  void present(const std::vector<render::PixelRect>& rects, int framebuffer_width, int framebuffer_height) const;

 private:
  void (*copy_)() = nullptr;  // glXCopySubBufferMESA
  void* display_ = nullptr;
  unsigned long drawable_ = 0;
};

}  // namespace fieldlens::gui
