#pragma once
// Shooting_Success over the pitch, computed in a fragment shader (shaders/heatmap.frag) into
// an R32F field-resolution texture, then mapped to colour (shaders/colormap.frag) into an
// RGBA8 texture the field draws as one quad. Both passes run only when the inputs change.
// Needs a current GL 3.3 core context for its whole life.
#include <cstdint>
#include <vector>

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
  int width() const { return width_; }
  int height() const { return height_; }
  int render_count() const { return render_count_; }
  // S per texel, row-major, row j at y = -pitch_width/2 + (j + 0.5) * cell.
  std::vector<float> read_values() const;

 private:
  void resize(int width, int height);

  GLuint value_program_ = 0;
  GLuint colour_program_ = 0;
  GLuint vao_ = 0;
  GLuint value_texture_ = 0;
  GLuint colour_texture_ = 0;
  GLuint value_fbo_ = 0;
  GLuint colour_fbo_ = 0;
  int width_ = 0;
  int height_ = 0;
  int render_count_ = 0;
  bool have_last_ = false;
  HeatmapInputs last_;
};

}  // namespace fieldlens::render
