#pragma once
// The frame of the GUI, without a window: an EGL surfaceless context, an RGBA8 FBO of the
// requested size, an ImGui context with no platform backend (io set by hand) and the
// prebuilt OpenGL3 renderer backend. One per thread; tests may make several in turn.
#include <memory>
#include <string>

#include "app/headless/egl_context.h"
#include "app/headless/image.h"
#include "app/frame/frame.h"
#include "app/render/partial_frame.h"

struct ImGuiContext;
struct ImGuiIO;

namespace fieldlens::headless {

class HeadlessRenderer {
 public:
  static std::unique_ptr<HeadlessRenderer> create(int width, int height, std::string& error);
  ~HeadlessRenderer();
  HeadlessRenderer(const HeadlessRenderer&) = delete;
  HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

  // One frame: NewFrame, input + field + UI, Render into the FBO. Set io() input before.
  view::UiRequests frame(view::ViewState& view, const view::ShowSource& source,
                           const view::FrameStatus& status, float dt_seconds = 1.0f / 60.0f);
  // `frames` frames (ImGui's first differs from the later ones), then the pixels.
  Image render(view::ViewState& view, const view::ShowSource& source, const view::FrameStatus& status,
               int frames = 3);
  Image read_pixels() const;
  // Waits until the GPU (llvmpipe) has drawn everything: for timing a frame.
  void finish() const;

  ImGuiIO& io();
  frame::Frame& renderer() { return *renderer_; }
  // Draw each frame over the last one, only where it changed, as the window does (off: whole
  // frames); the rectangles the last frame drew.
  void set_partial_redraw(bool on) {
    partial_on_ = on;
    partial_.set_enabled(on);
  }
  const std::vector<render::PixelRect>& last_drawn_rects() const { return drawn_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  HeadlessRenderer() = default;
  std::unique_ptr<EglContext> egl_;
  ImGuiContext* imgui_ = nullptr;
  std::unique_ptr<frame::Frame> renderer_;
  render::PartialRedraw partial_;
  bool partial_on_ = false;
  std::vector<render::PixelRect> drawn_;
  unsigned fbo_ = 0, colour_ = 0;
  int width_ = 0, height_ = 0;
};

// Maps ImGui's named keys to GLFW's codes (app/view/keys.h), as the GLFW backend does.
void set_glfw_key_map(ImGuiIO& io);

}  // namespace fieldlens::headless
