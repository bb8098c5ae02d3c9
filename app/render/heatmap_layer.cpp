// The heatmap's legend bar. The heatmap itself is not in the ImGui lists: the host copies
// HeatmapRenderer's composite in place of the grass (FieldBackground), under every layer.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "app/render/field_layers.h"
#include "app/render/field_legend.h"
#include "app/render/heatmap_contours.h"
#include "app/render/heatmap_renderer.h"

namespace fieldlens::render {
namespace {

class HeatmapLayer final : public FieldLayer {
 public:
  std::string_view name() const override { return "heatmap"; }
  void draw(const LayerContext& c) const override {
    if (!c.heatmap || !c.heatmap_inputs) return;
    if (c.contours) draw_contours(c);
    draw_legend(c);
  }

 private:
  // Thin white lines at the chosen levels, the shoot threshold thicker in orange, each
  // labelled once (at its middle segment in the marching order).
  static void draw_contours(const LayerContext& c) {
    for (const ContourLine& line : c.contours->lines()) {
      if (line.segments.empty()) continue;
      const ImU32 colour = line.shoot_threshold ? IM_COL32(255, 150, 40, 255) : IM_COL32(255, 255, 255, 170);
      const float width = line.shoot_threshold ? 2.0f : 1.0f;
      if (c.view.playing) draw_thinned_paths(c.moving, c.transform, line.paths, colour, width);
      else
        for (const model::ContourSegment& s : line.segments)
          c.moving.AddLine(to_im(c.transform.to_screen(s.a)), to_im(c.transform.to_screen(s.b)), colour, width);
      char label[32];
      std::snprintf(label, sizeof label, line.shoot_threshold ? "shoot %.3g" : "%.3g", line.level);
      const model::ContourSegment& s = line.segments[line.segments.size() / 2];
      c.moving.AddText(to_im(c.transform.to_screen(s.a)), colour, label);
    }
  }

  static void draw_legend(const LayerContext& c) {
    const HeatmapInputs& in = *c.heatmap_inputs;
    char title[48];
    if (in.defensive) std::snprintf(title, sizeof title, "D %c", model::side_char(in.shooter.side));
    else if (in.xg) std::snprintf(title, sizeof title, "xG %c%d", model::side_char(in.shooter.side), in.shooter.unum);
    else std::snprintf(title, sizeof title, "S %c%d", model::side_char(in.shooter.side), in.shooter.unum);
    // Log: one tick a decade from 1 down to 10^kHeatmapLogMin; linear: quarters of [0, 1].
    const int ticks = in.log_scale ? static_cast<int>(-kHeatmapLogMin) : 4;
    draw_field_legend(c.draw, c.transform.viewport(), title, [](double t) { return viridis(t); }, ticks, [&](int k) {
      char tick[16];
      if (!in.log_scale) std::snprintf(tick, sizeof tick, "%.2g", 1.0 - static_cast<double>(k) / ticks);
      else if (k == 0) std::snprintf(tick, sizeof tick, "1");
      else std::snprintf(tick, sizeof tick, "1e-%d", k);
      return std::string(tick);
    });
  }
};

}  // namespace

std::unique_ptr<FieldLayer> make_heatmap_layer() { return std::make_unique<HeatmapLayer>(); }

ImU32 viridis(double t) {
  // The colormap.frag polynomial, for the legend.
  static constexpr double c[7][3] = {
      {0.2777273272234177, 0.005407344544966578, 0.3340998053353061},
      {0.1050930431085774, 1.404613529898575, 1.384590162594685},
      {-0.3308618287255563, 0.214847559468213, 0.09509516302823659},
      {-4.634230498983486, -5.799100973351585, -19.33244095627987},
      {6.228269936347081, 14.17993336680509, 56.69055260068105},
      {4.776384997670288, -13.74514537774601, -65.35303263337234},
      {-5.435455855934631, 4.645852612178535, 26.3124352495832}};
  t = std::clamp(t, 0.0, 1.0);
  int rgb[3];
  for (int k = 0; k < 3; ++k) {
    double v = c[6][k];
    for (int i = 5; i >= 0; --i) v = c[i][k] + t * v;
    rgb[k] = static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
  }
  return IM_COL32(rgb[0], rgb[1], rgb[2], 255);
}

}  // namespace fieldlens::render
