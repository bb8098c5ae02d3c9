#pragma once
// Draws the frame only inside some rectangles of the bound framebuffer, leaving the rest as
// the last frame left it: the field's background cleared there, then ImGui's draw data with
// each command's scissor box cut to the rectangle (the pixels inside are the full redraw's).
#include <vector>

#include "imgui.h"

#include "app/render/dirty_region.h"
#include "app/render/field_layers.h"

namespace fieldlens::render {

class FieldRenderer;

// Needs the current GL context and ImGui's OpenGL3 backend with base vertices
// (ImGuiBackendFlags_RendererHasVtxOffset: GL 3.2 and later); `data` is this frame's
// ImGui::GetDrawData(), read only.
void draw_frame_in_rects(ImDrawData& data, const FieldBackground& background, int framebuffer_width,
                         int framebuffer_height, const std::vector<PixelRect>& rects);

// The host's side: keeps the last frame's draw data and draws into the bound framebuffer,
// which must still hold the last frame, only what changed since.
class PartialRedraw {
 public:
  // After ImGui::Render(). Draws everything when `full` (the framebuffer's content is lost or
  // new), when the renderer used its static field cache (not in the draw data) or when the
  // change is not one the draw data describes. Returns the rectangles drawn (one covering the
  // framebuffer for a full redraw, none when nothing changed).
  const std::vector<PixelRect>& draw(ImDrawData& data, FieldRenderer& renderer, int framebuffer_width,
                                     int framebuffer_height, bool full);
  // Only whole frames from now on (the host presents by swapping).
  void set_enabled(bool on) {
    enabled_ = on;
    last_.valid = false;
  }
  bool enabled() const { return enabled_; }

 private:
  FrameSnapshot last_, current_;
  std::vector<PixelRect> drawn_;
  bool enabled_ = true;
};

}  // namespace fieldlens::render
