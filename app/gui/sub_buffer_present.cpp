#include "app/gui/sub_buffer_present.h"

#include "app/gui/glx_context.h"

#include "app/gui/glfw_x11.h"

namespace fieldlens::gui {
namespace {
using CopySubBuffer = void (*)(Display*, GLXDrawable, int x, int y, int width, int height);
}  // namespace

SubBufferPresent::SubBufferPresent(GLFWwindow* window) {
  if (glfwGetWindowAttrib(window, GLFW_CONTEXT_CREATION_API) != GLFW_NATIVE_CONTEXT_API) return;
  if (!glfwExtensionSupported("GLX_MESA_copy_sub_buffer")) return;  // looks in the GLX extensions too
  Display* display = glfwGetX11Display();
  const GLXWindow drawable = glfwGetGLXWindow(window);
  const GLFWglproc copy = glfwGetProcAddress("glXCopySubBufferMESA");
  if (!display || !drawable || !copy) return;
  display_ = display;
  drawable_ = drawable;
  copy_ = copy;
}

SubBufferPresent::SubBufferPresent(const GlxContext& context) {
  if (!context.has_extension("GLX_MESA_copy_sub_buffer")) return;
  display_ = context.display();
  drawable_ = context.drawable();
  copy_ = context.proc_address("glXCopySubBufferMESA");
}

void SubBufferPresent::present(const std::vector<render::PixelRect>& rects, int framebuffer_width,
                               int framebuffer_height) const {
  const auto copy = reinterpret_cast<CopySubBuffer>(copy_);
  auto* display = static_cast<Display*>(display_);
  // One copy of their bounding box: each glXCopySubBufferMESA waits for the X server (XSync),
  // which costs this process more than the server's copying of the pixels between them.
  render::PixelRect r;
  for (const render::PixelRect& each : rects) r = render::bounding(r, each);
  // Never a pixel outside the framebuffer: the driver would ask X for it (BadValue).
  r = render::intersection(r, render::PixelRect{0, 0, framebuffer_width, framebuffer_height});
  // GLX counts rows from the bottom, as glScissor does.
  if (!r.empty()) copy(display, drawable_, r.x0, framebuffer_height - r.y1, r.x1 - r.x0, r.y1 - r.y0);
}

}  // namespace fieldlens::gui
