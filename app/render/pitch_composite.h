#pragma once
// A colour target the size of the pitch on screen that a field pass fills (the heatmap's colours,
// pitch control's stretched ones) and the host copies in place of the grass clear
// (FieldBackground::heatmap_framebuffer). It is redrawn only when the render it shows or the
// rectangles it covers change; the owner draws into it, this keeps the target and the key.
#include <array>
#include <optional>

#include "app/render/field_layers.h"
#include "app/render/gl.h"

namespace fieldlens::render {

class PitchComposite {
 public:
  explicit PitchComposite(const char* what) : what_(what) {}  // names it in errors
  ~PitchComposite();
  PitchComposite(const PitchComposite&) = delete;
  PitchComposite& operator=(const PitchComposite&) = delete;

  // Where the composite must be drawn again to show render number `render` of `background`'s
  // pitch rectangle (clipped to the view) of a pitch drawn over `pitch`: that rectangle, in
  // framebuffer pixels. Nothing when it shows that already, or when there is nothing to show
  // (then width() is 0). Pure: no GL.
  std::optional<PixelRect> stale(const FieldBackground& background, const ScreenRect& pitch, bool swapped,
                                 int render);
  // After stale() gave `rect`: the target sized to it (remade when the size changed; the GL state
  // it changes is the caller's to guard) and noted as showing that render.
  void remake_for(const PixelRect& rect);

  GLuint framebuffer() const { return fbo_; }
  GLuint texture() const { return texture_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int count() const { return count_; }  // how many times it was drawn

 private:
  using Key = std::array<float, 9>;
  Key key_of(const PixelRect& rect, const ScreenRect& pitch, bool swapped) const;

  const char* what_;
  GLuint texture_ = 0;
  GLuint fbo_ = 0;
  int width_ = 0, height_ = 0;
  int count_ = 0;
  int render_ = -1;  // the render it shows
  Key key_{};
  int pending_render_ = -1;
  Key pending_key_{};
};

}  // namespace fieldlens::render
