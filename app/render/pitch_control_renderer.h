#pragma once
// The dominance margin or pitch control over the pitch at field resolution, and its colour over
// the grass per texel, from one of two sources (ControlSource): a fragment shader
// (shaders/pitch_control.frag) into an R32F and an RGBA8 texture, both read back, or the CPU's
// vectorised grid (model/control_grid.h) and colours worked out the same way. The boundary line is
// marched on the values and drawn as polylines, and the colours are stretched to the pitch's
// screen size on the CPU (bilinear_stretch.h: llvmpipe's per-pixel texture read cost about three
// times as much) into the composite that the host copies in place of the grass, as it does the
// heatmap's (FieldBackground::heatmap_framebuffer). Each step runs only when its inputs change.
// Needs a current GL 3.3 core context for its whole life.
#include <array>
#include <vector>

#include "app/render/bilinear_stretch.h"
#include "app/render/field_layers.h"
#include "app/render/heatmap_contour_paths.h"
#include "app/render/gl.h"
#include "app/render/pitch_composite.h"
#include "app/render/pitch_control_inputs.h"

namespace fieldlens::render {

// Where the values come from. The shader evaluates all 22 players at every texel (GLSL gets no
// per-tile lists), which a GPU does for nothing; a software rasteriser runs it on the CPU, where
// the grid, skipping per tile the players who cannot be first, is ~10x cheaper (BENCHMARKS.md).
enum class ControlSource { Shader, CpuGrid };
// CpuGrid when the current context renders in software (llvmpipe, softpipe, swrast), else Shader.
ControlSource control_source_for_current_context();

class PitchControlRenderer {
 public:
  explicit PitchControlRenderer(ControlSource source = control_source_for_current_context());
  ~PitchControlRenderer();
  PitchControlRenderer(const PitchControlRenderer&) = delete;
  PitchControlRenderer& operator=(const PitchControlRenderer&) = delete;

  // Re-renders when `inputs` differ from the last ones; returns true when it did.
  bool update(const PitchControlInputs& inputs);
  // The colours over the grass for the pitch rectangle `background` (clipped to the view) of a
  // pitch drawn over `pitch` (its whole rectangle, screen pixels); redrawn only when the values
  // or the rectangles changed.
  void compose(const FieldBackground& background, const ScreenRect& pitch, bool swapped);
  GLuint composite_framebuffer() const { return composite_.framebuffer(); }
  int composite_width() const { return composite_.width(); }
  int composite_height() const { return composite_.height(); }
  int compose_count() const { return composite_.count(); }
  // The boundary (P = 0.5 / margin 0) as joined polylines in field metres, from the last update.
  const std::vector<ContourPath>& boundary() const { return boundary_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int render_count() const { return render_count_; }
  ControlSource source() const { return source_; }
  // The value per texel of the last update, row-major, row j at y = -pitch_width/2 + (j + 0.5) * cell.
  const std::vector<float>& values() const { return values_; }
  const Rgba8Image& colours() const { return colours_; }

 private:
  void resize(int width, int height);
  void set_uniforms(const PitchControlInputs& in, int w, int h) const;
  void render_in_shader(const PitchControlInputs& in, int w, int h);  // values_ and colours_ read back
  void compute_on_cpu(const PitchControlInputs& in, int w, int h);

  ControlSource source_;

  enum class Uniform {
    Origin, Cell, Motion, Body, Run, Inverse, PitchControl, Attacking, Scale, Never, Level, Gain,
    NearAbove, FarAbove, NearBelow, FarBelow
  };
  GLuint program_ = 0;
  std::vector<GLint> uniforms_;
  GLuint vao_ = 0;
  GLuint value_texture_ = 0;   // attachment 0: the value per texel
  GLuint colour_texture_ = 0;  // attachment 1: its colour over the grass, opaque
  GLuint fbo_ = 0;
  PitchComposite composite_{"pitch control: composite"};
  std::vector<float> values_;
  Rgba8Image colours_;    // the colour per texel
  Rgba8Image stretched_;  // the composite's pixels
  std::vector<ContourPath> boundary_;
  int width_ = 0, height_ = 0;
  int render_count_ = 0;
  bool have_last_ = false;
  PitchControlInputs last_;
};

}  // namespace fieldlens::render
