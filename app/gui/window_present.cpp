#include "app/gui/window_present.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/gui/glx_context.h"

namespace fieldlens::gui {

WindowPresent::WindowPresent(const GlxContext* glx, GLFWwindow* window, bool partial_wanted)
    : glx_(glx),
      window_(window),
      sub_buffer_(glx ? SubBufferPresent(*glx) : SubBufferPresent(window)),
      partial_(partial_wanted && sub_buffer_.available()) {}

PresentPlan WindowPresent::begin_frame(FramebufferSize size, bool exposed) {
  const PresentPlan plan = plan_present(last_, size, exposed, partial_);
  if (plan.revalidate_first) swap();
  return plan;
}

void WindowPresent::end_frame(const PresentPlan& plan, const std::vector<render::PixelRect>& drawn,
                              FramebufferSize size) {
  if (!plan.draw) return;
  if (plan.swap) swap();
  else sub_buffer_.present(drawn, size.width, size.height);  // the back buffer stays: the next frame draws over it
  last_ = {size, plan.swap};
}

void WindowPresent::swap() const {
  if (glx_) glx_->swap_buffers();
  else glfwSwapBuffers(window_);
}

}  // namespace fieldlens::gui
