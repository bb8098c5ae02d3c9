#include "app/gui/glx_context.h"

#include <X11/Xlib.h>

#include <cstring>

#include "app/gui/glfw_x11.h"

namespace fieldlens::gui {
namespace {

// A failed glXCreateContextAttribsARB is an X error, which Xlib's default handler answers by
// exiting the process: catch it instead while the context is made, as GLFW does.
int g_x_error = 0;
int remember_x_error(Display*, XErrorEvent* event) {
  g_x_error = event->error_code;
  return 0;
}

bool in_list(const char* list, const char* name) {
  const std::size_t n = std::strlen(name);
  for (const char* p = list; p && (p = std::strstr(p, name)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// The config that draws into a window of `visual`: RGBA, double-buffered, 8 bits a colour,
// the fewest depth, stencil and sample bits (the frame uses none of them). Under Xvfb each
// visual has one config, so this reads 1 attribute of ~260 configs instead of 13 of 840.
GLXFBConfig config_for_visual(Display* display, int screen, VisualID visual) {
  const int wanted[] = {GLX_X_RENDERABLE, True, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT,
                        GLX_DOUBLEBUFFER, True, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, None};
  int count = 0;
  GLXFBConfig* configs = glXChooseFBConfig(display, screen, wanted, &count);
  GLXFBConfig best = nullptr;
  int best_extra_bits = 0;
  for (int i = 0; i < count; ++i) {
    int id = 0;
    if (glXGetFBConfigAttrib(display, configs[i], GLX_VISUAL_ID, &id) != Success || static_cast<VisualID>(id) != visual)
      continue;
    int depth = 0, stencil = 0, samples = 0;
    glXGetFBConfigAttrib(display, configs[i], GLX_DEPTH_SIZE, &depth);
    glXGetFBConfigAttrib(display, configs[i], GLX_STENCIL_SIZE, &stencil);
    glXGetFBConfigAttrib(display, configs[i], GLX_SAMPLES, &samples);
    const int extra_bits = depth + stencil + 64 * samples;
    if (!best || extra_bits < best_extra_bits) {
      best = configs[i];
      best_extra_bits = extra_bits;
    }
  }
  if (configs) XFree(configs);
  return best;
}

}  // namespace

std::unique_ptr<GlxContext> GlxContext::create(GLFWwindow* window, std::string& error) {
  Display* display = glfwGetX11Display();
  const Window x_window = window ? glfwGetX11Window(window) : 0;
  if (!display || !x_window) {
    error = "not an X11 window";
    return nullptr;
  }
  int major = 0, minor = 0;
  if (!glXQueryVersion(display, &major, &minor) || major < 1 || (major == 1 && minor < 3)) {
    error = "no GLX 1.3 on this display";
    return nullptr;
  }
  XWindowAttributes attributes{};
  if (!XGetWindowAttributes(display, x_window, &attributes) || !attributes.visual) {
    error = "cannot read the window's visual";
    return nullptr;
  }
  const int screen = XScreenNumberOfScreen(attributes.screen);
  const char* extensions = glXQueryExtensionsString(display, screen);
  const auto create_context = reinterpret_cast<PFNGLXCREATECONTEXTATTRIBSARBPROC>(
      glXGetProcAddressARB(reinterpret_cast<const GLubyte*>("glXCreateContextAttribsARB")));
  if (!in_list(extensions, "GLX_ARB_create_context_profile") || !create_context) {
    error = "no GLX_ARB_create_context_profile";
    return nullptr;
  }
  const GLXFBConfig config = config_for_visual(display, screen, XVisualIDFromVisual(attributes.visual));
  if (!config) {
    error = "no GLX config for the window's visual";
    return nullptr;
  }
  const int context_attributes[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 3, GLX_CONTEXT_MINOR_VERSION_ARB, 3,
                                    GLX_CONTEXT_PROFILE_MASK_ARB, GLX_CONTEXT_CORE_PROFILE_BIT_ARB,
                                    GLX_CONTEXT_FLAGS_ARB, GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB, None};
  XSync(display, False);
  g_x_error = 0;
  const auto previous_handler = XSetErrorHandler(remember_x_error);
  GLXContext context = create_context(display, config, nullptr, True, context_attributes);
  const GLXWindow drawable = context ? glXCreateWindow(display, config, x_window, nullptr) : 0;
  XSync(display, False);
  XSetErrorHandler(previous_handler);
  if (!context || !drawable || g_x_error) {
    if (drawable) glXDestroyWindow(display, drawable);
    if (context) glXDestroyContext(display, context);
    error = "no OpenGL 3.3 core context (X error " + std::to_string(g_x_error) + ")";
    return nullptr;
  }
  std::unique_ptr<GlxContext> out(new GlxContext);
  out->display_ = display;
  out->screen_ = screen;
  out->context_ = context;
  out->drawable_ = drawable;
  return out;
}

GlxContext::~GlxContext() {
  auto* display = static_cast<Display*>(display_);
  if (glXGetCurrentContext() == static_cast<GLXContext>(context_)) glXMakeCurrent(display, None, nullptr);
  glXDestroyWindow(display, drawable_);
  glXDestroyContext(display, static_cast<GLXContext>(context_));
}

void GlxContext::make_current() const {
  glXMakeCurrent(static_cast<Display*>(display_), drawable_, static_cast<GLXContext>(context_));
}

void GlxContext::swap_buffers() const { glXSwapBuffers(static_cast<Display*>(display_), drawable_); }

void GlxContext::set_swap_interval(int interval) const {
  auto* display = static_cast<Display*>(display_);
  if (has_extension("GLX_EXT_swap_control")) {
    if (const auto swap = reinterpret_cast<PFNGLXSWAPINTERVALEXTPROC>(proc_address("glXSwapIntervalEXT")))
      swap(display, drawable_, interval);
  } else if (has_extension("GLX_MESA_swap_control")) {
    if (const auto swap = reinterpret_cast<int (*)(unsigned)>(proc_address("glXSwapIntervalMESA")))
      swap(static_cast<unsigned>(interval));
  }
}

bool GlxContext::has_extension(const char* name) const {
  return in_list(glXQueryExtensionsString(static_cast<Display*>(display_), screen_), name);
}

void (*GlxContext::proc_address(const char* name) const)() {
  return glXGetProcAddressARB(reinterpret_cast<const GLubyte*>(name));
}

}  // namespace fieldlens::gui
