#pragma once
// Shooting_Success (or Defensive) over the pitch, computed in a fragment shader
// (shaders/heatmap.frag) into an R32F field-resolution texture and, in the same pass, mapped
// to colour (shaders/colormap.glsl) into an RGBA8 texture the field draws as one quad. The
// pass runs only when the inputs change; nothing is read back during a frame.
// Needs a current GL 3.3 core context for its whole life.
#include <array>
#include <cstdint>
#include <vector>

#include "app/render/field_layers.h"
#include "app/render/gl.h"
#include "app/render/heatmap_inputs.h"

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
  GLuint composite_framebuffer() const { return composite_fbo_; }
  int composite_width() const { return composite_width_; }
  int composite_height() const { return composite_height_; }
  int compose_count() const { return compose_count_; }
  // While playing (the values change every show, so a kept composite would be remade every
  // frame anyway): the same picture drawn straight into the bound framebuffer (fb_height
  // pixels high, `scale` pixels per screen pixel) over the pitch rectangle `background` only,
  // under what is there: the static field cache's copy, its pitch left transparent
  // (FieldBackground::pitch_transparent). One pass instead of a
  // composite, its copy and the cached layers' triangles drawn again over it.
  void compose_under(const FieldBackground& background, const ScreenRect& pitch, bool swapped, int fb_height,
                     float scale);
  int width() const { return width_; }
  int height() const { return height_; }
  int render_count() const { return render_count_; }
  // The value (S, or D) per texel, row-major, row j at y = -pitch_width/2 + (j + 0.5) * cell.
  std::vector<float> read_values() const;

 private:
  void resize(int width, int height);
  // The colours over the grass into the bound viewport, which shows the screen rectangle
  // (left, top)-(right, bottom) of a pitch drawn over `pitch` (screen pixels).
  void draw_over_pitch(float left, float top, float right, float bottom, const ScreenRect& pitch, bool swapped) const;

  // Uniform locations, looked up once, in the order of the constructor's list.
  enum class Uniform {
    Origin, Cell, GoalX, Post1, Post2, DUnit, F, FMax, PressRadius, Defensive, CountTriangle, CountPress,
    OpponentCount, Opponents, LogScale, LogMin, Opacity
  };
  GLuint program_ = 0;
  std::vector<GLint> uniforms_;
  GLuint vao_ = 0;
  GLuint value_texture_ = 0;   // attachment 0: the value per texel
  GLuint colour_texture_ = 0;  // attachment 1: its colour
  GLuint fbo_ = 0;
  GLuint composite_program_ = 0;
  GLint composite_uv_min_ = -1, composite_uv_max_ = -1;
  GLuint composite_texture_ = 0;
  GLuint composite_fbo_ = 0;
  int composite_width_ = 0, composite_height_ = 0;
  int compose_count_ = 0;
  int composed_render_ = -1;  // render_count_ when the composite was made
  std::array<float, 9> composed_for_{};
  int width_ = 0;
  int height_ = 0;
  int render_count_ = 0;
  bool have_last_ = false;
  HeatmapInputs last_;
};

}  // namespace fieldlens::render
