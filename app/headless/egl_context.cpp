#include "app/headless/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>

namespace fieldlens::headless {
namespace {

std::string egl_error(const char* what) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s failed (EGL error 0x%04x)", what, eglGetError());
  return buf;
}

}  // namespace

std::unique_ptr<EglContext> EglContext::create(std::string& error) {
  // The explicit surfaceless platform: eglGetDisplay(EGL_DEFAULT_DISPLAY) fails without
  // DISPLAY and silently picks X11 with it (docs/toolchain.md section 3).
  const auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) {
    error = "EGL: eglGetPlatformDisplayEXT is missing";
    return nullptr;
  }
  EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) {
    error = egl_error("eglGetPlatformDisplayEXT(surfaceless)");
    return nullptr;
  }
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) {
    error = egl_error("eglInitialize");
    return nullptr;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    error = egl_error("eglBindAPI(OpenGL)");
    eglTerminate(display);
    return nullptr;
  }
  const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, config_attribs, &config, 1, &count) || count == 0) config = nullptr;
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_NONE};
  EGLContext context = eglCreateContext(display, config ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) {
    error = egl_error("eglCreateContext(GL 3.3 core)");
    eglTerminate(display);
    return nullptr;
  }
  std::unique_ptr<EglContext> out(new EglContext);
  out->display_ = display;
  out->context_ = context;
  if (!out->make_current()) {
    error = egl_error("eglMakeCurrent(surfaceless)");
    return nullptr;
  }
  return out;
}

EglContext::~EglContext() {
  if (!display_) return;
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (context_) eglDestroyContext(display_, context_);
  // No eglTerminate: the display is shared by every context of the process, and Mesa
  // tears it down at exit.
}

bool EglContext::make_current() const {
  return eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
}

}  // namespace fieldlens::headless
