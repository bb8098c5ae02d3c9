#pragma once
// The heatmap's field (S, D or xG) over the pitch: its values computed on the CPU
// (HeatmapValues: the model's vectorised grid) into an R32F field-resolution texture, mapped
// to colour (shaders/heatmap_colour.frag + colormap.glsl) into an RGBA8 texture of the same
// size, which the field draws as one quad. Recomputed only when the inputs change.
// Needs a current GL 3.3 core context for its whole life.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "app/render/field_layers.h"
#include "app/render/gl.h"
#include "app/render/heatmap_inputs.h"
#include "app/render/heatmap_values.h"
#include "app/render/pitch_composite.h"

namespace fieldlens::render {

inline constexpr float kHeatmapLogMin = -4.0f;  // darkest colour: S = 1e-4

class HeatmapRenderer {
 public:
  HeatmapRenderer();
  ~HeatmapRenderer();
  HeatmapRenderer(const HeatmapRenderer&) = delete;
  HeatmapRenderer& operator=(const HeatmapRenderer&) = delete;

  // Re-renders when `inputs` differ from the last ones; returns true when it did.
  bool update(const HeatmapInputs& inputs);
  GLuint colour_texture() const { return colour_texture_; }
  // The colour texture laid over the grass at the screen's resolution for the pitch
  // rectangle `background` (clipped to the view) of a pitch drawn over `pitch` (its whole
  // rectangle, screen pixels). Redrawn only when the values or the rectangles changed; the
  // host then copies it into the frame instead of clearing the grass (FieldBackground).
  void compose(const FieldBackground& background, const ScreenRect& pitch, bool swapped);
  GLuint composite_framebuffer() const { return composite_.framebuffer(); }
  int composite_width() const { return composite_.width(); }
  int composite_height() const { return composite_.height(); }
  int compose_count() const { return composite_.count(); }
  // While playing (the values change every show, so a kept composite would be remade every
  // frame anyway): the same picture drawn straight into the bound framebuffer (fb_height
  // pixels high, `scale` pixels per screen pixel) over the pitch rectangle `background` only,
  // under what is there: the static field cache's copy, its pitch left transparent
  // (FieldBackground::pitch_transparent). One pass instead of a
  // composite, its copy and the cached layers' triangles drawn again over it.
  void compose_under(const FieldBackground& background, const ScreenRect& pitch, bool swapped, int fb_height,
                     float scale);
  // The colour texture over the grass straight into the bound framebuffer (fb_height pixels
  // high, `scale` per screen pixel), opaque, over the pitch rectangle `background` within the
  // caller's scissor box: the composite's pixels without a composite (the same texture
  // coordinates per pixel). Returns false when there is nothing to draw.
  bool draw_direct(const FieldBackground& background, int fb_height, float scale) const;
  int width() const { return width_; }
  int height() const { return height_; }
  int render_count() const { return render_count_; }
  // The texels whose values differ from the render before the last one (null: all of them).
  std::shared_ptr<const std::vector<TexelRect>> changes() const { return changes_; }
  // The value (S, or D) per texel, row-major, row j at y = -pitch_width/2 + (j + 0.5) * cell.
  std::vector<float> read_values() const;

 private:
  void resize(int width, int height);
  // The colours over the grass into the bound viewport, which shows the screen rectangle
  // (left, top)-(right, bottom) of a pitch drawn over `pitch` (screen pixels).
  void draw_over_pitch(float left, float top, float right, float bottom, const ScreenRect& pitch, bool swapped) const;

  void upload_values(const Eigen::ArrayXXf& values);

  GLuint program_ = 0;  // values to colours
  GLint log_scale_ = -1, log_min_ = -1, opacity_ = -1;
  GLuint vao_ = 0;
  HeatmapValues values_;
  std::vector<float> upload_;  // the values row-major, as GL takes them
  std::vector<float> previous_upload_;
  std::shared_ptr<const std::vector<TexelRect>> changes_;
  GLuint value_texture_ = 0;   // the value per texel, uploaded
  GLuint colour_texture_ = 0;  // its colour, drawn
  GLuint fbo_ = 0;             // the colour texture
  GLuint value_fbo_ = 0;       // the value texture, for read_values
  GLuint composite_program_ = 0;
  GLint composite_uv_min_ = -1, composite_uv_max_ = -1;
  PitchComposite composite_{"heatmap: composite"};
  int width_ = 0;
  int height_ = 0;
  int render_count_ = 0;
  bool have_last_ = false;
  HeatmapInputs last_;
};

}  // namespace fieldlens::render
