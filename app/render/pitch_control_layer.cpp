// The dominance / pitch-control boundary line and legend bar, where the heatmap's stands. The
// field itself is not in the ImGui lists: the host stretches PitchControlRenderer's colours in
// place of the grass.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/render/field_layers.h"
#include "app/render/field_legend.h"
#include "app/render/heatmap_contour_paths.h"
#include "app/render/heatmap_contours.h"
#include "app/render/pitch_control_inputs.h"

namespace fieldlens::render {
namespace {

ImU32 rgb(float r, float g, float b) {
  const auto byte = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  return IM_COL32(byte(r), byte(g), byte(b), 255);
}

class PitchControlLayer final : public FieldLayer {
 public:
  std::string_view name() const override { return "pitch-control"; }
  void draw(const LayerContext& c) const override {
    if (!c.pitch_control) return;
    if (c.pitch_control_boundary) draw_boundary(c, *c.pitch_control_boundary);
    draw_legend(c, *c.pitch_control);
  }

 private:
  static void draw_boundary(const LayerContext& c, const std::vector<ContourPath>& paths) {
    draw_thinned_paths(c.draw, c.transform, paths, IM_COL32(20, 20, 20, 255), 1.5f);
    end_shape(c.draw);
  }

  static void draw_legend(const LayerContext& c, const PitchControlInputs& in) {
    const bool control = in.field == ControlField::PitchControl;
    const ControlColours colours = control_colours(in.field, in.opacity);
    char title[48];
    if (control) std::snprintf(title, sizeof title, "P(%c)", model::side_char(in.attacking));
    else std::snprintf(title, sizeof title, "first");
    // Top: P = 1 / the left side 10 cycles first.
    const auto colour_at = [&](double t) {
      const Rgb k = control_colour(colours, control ? t : (2 * t - 1) * 10.0);
      return rgb(k.r, k.g, k.b);
    };
    draw_field_legend(c.draw, c.transform.viewport(), title, colour_at, 4, [&](int k) {
      char tick[16];
      if (control) std::snprintf(tick, sizeof tick, "%.2g", 1.0 - k / 4.0);
      else if (k == 2) std::snprintf(tick, sizeof tick, "0");
      else std::snprintf(tick, sizeof tick, "%s%c", k == 0 || k == 4 ? "10 " : "5 ", k < 2 ? 'l' : 'r');
      return std::string(tick);
    });
  }
};

}  // namespace

std::unique_ptr<FieldLayer> make_pitch_control_layer() { return std::make_unique<PitchControlLayer>(); }

}  // namespace fieldlens::render
