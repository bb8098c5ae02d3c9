#include "app/render/pitch_composite.h"

#include <algorithm>

#include "app/render/render_target.h"

namespace fieldlens::render {

PitchComposite::~PitchComposite() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &texture_);
}

PitchComposite::Key PitchComposite::key_of(const PixelRect& r, const ScreenRect& pitch, bool swapped) const {
  return {static_cast<float>(r.x0), static_cast<float>(r.y0), static_cast<float>(r.x1 - r.x0),
          static_cast<float>(r.y1 - r.y0), pitch.x0, pitch.y0, pitch.x1, pitch.y1, swapped ? 1.0f : 0.0f};
}

std::optional<PixelRect> PitchComposite::stale(const FieldBackground& bg, const ScreenRect& pitch, bool swapped,
                                               int render) {
  PixelRect r = pitch_pixels(bg);
  r.x1 = r.x0 + std::clamp(r.x1 - r.x0, 0, 8192);
  r.y1 = r.y0 + std::clamp(r.y1 - r.y0, 0, 8192);
  if (r.empty() || render == 0) {
    width_ = height_ = 0;
    return std::nullopt;
  }
  const Key key = key_of(r, pitch, swapped);
  if (render_ == render && key == key_ && width_ == r.x1 - r.x0 && height_ == r.y1 - r.y0) return std::nullopt;
  pending_key_ = key;
  pending_render_ = render;
  return r;
}

void PitchComposite::remake_for(const PixelRect& r) {
  const int w = r.x1 - r.x0, h = r.y1 - r.y0;
  if (w != width_ || h != height_ || !fbo_) {
    remake_colour_target(fbo_, texture_, w, h, what_);
    width_ = w;
    height_ = h;
  }
  key_ = pending_key_;
  render_ = pending_render_;
  ++count_;
}

}  // namespace fieldlens::render
