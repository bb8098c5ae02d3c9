// The dominance / pitch-control boundary line and legend bar, where the heatmap's stands. The
// field itself is not in the ImGui lists: the host stretches PitchControlRenderer's colours in
// place of the grass.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/render/field_layers.h"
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
  // Each boundary path thinned on screen (sub-pixel) and drawn as one dark polyline.
  static void draw_boundary(const LayerContext& c, const std::vector<ContourPath>& paths) {
    std::vector<ImVec2> points;
    for (const ContourPath& path : paths) {
      ContourPath on_screen{{}, path.closed};
      on_screen.points.reserve(path.points.size());
      for (const model::Vec2& p : path.points) on_screen.points.push_back(c.transform.to_screen(p));
      const ContourPath thin = simplify_contour_path(on_screen, kContourThinningPlayingPx);
      points.clear();
      for (const model::Vec2& p : thin.points) points.push_back(to_im(p));
      c.draw.AddPolyline(points.data(), static_cast<int>(points.size()), IM_COL32(20, 20, 20, 255),
                         thin.closed ? ImDrawFlags_Closed : ImDrawFlags_None, 1.5f);
    }
    end_shape(c.draw);
  }

  static void draw_legend(const LayerContext& c, const PitchControlInputs& in) {
    const bool control = in.field == ControlField::PitchControl;
    const auto& vp = c.transform.viewport();
    const float x1 = static_cast<float>(vp.origin.x() + vp.size.x()) - 46.0f;
    const float y0 = static_cast<float>(vp.origin.y() + vp.size.y()) - 190.0f;
    const float h = 150.0f, w = 12.0f;
    c.draw.AddRectFilled(ImVec2(x1 - 40, y0 - 22), ImVec2(x1 + w + 40, y0 + h + 8), IM_COL32(0, 0, 0, 150), 4.0f);
    const ControlColours colours = control_colours(in.field, in.opacity);
    const int steps = 50;
    for (int i = 0; i < steps; ++i) {
      const double t = 1.0 - (i + 0.5) / steps;  // top: P = 1 / the left side 10 cycles first
      const Rgb k = control_colour(colours, control ? t : (2 * t - 1) * 10.0);
      const ImU32 colour = rgb(k.r, k.g, k.b);
      c.draw.AddRectFilled(ImVec2(x1, y0 + h * i / steps), ImVec2(x1 + w, y0 + h * (i + 1) / steps + 0.5f), colour);
    }
    char label[48];
    if (control) std::snprintf(label, sizeof label, "P(%c)", model::side_char(in.attacking));
    else std::snprintf(label, sizeof label, "first");
    c.draw.AddText(ImVec2(x1 - 30, y0 - 18), IM_COL32(255, 255, 255, 255), label);
    for (int k = 0; k <= 4; ++k) {
      const float y = y0 + h * k / 4;
      c.draw.AddLine(ImVec2(x1 - 3, y), ImVec2(x1, y), IM_COL32(255, 255, 255, 255));
      char tick[16];
      if (control) std::snprintf(tick, sizeof tick, "%.2g", 1.0 - k / 4.0);
      else if (k == 2) std::snprintf(tick, sizeof tick, "0");
      else std::snprintf(tick, sizeof tick, "%s%c", k == 0 || k == 4 ? "10 " : "5 ", k < 2 ? 'l' : 'r');
      c.draw.AddText(ImVec2(x1 + w + 4, y - 7), IM_COL32(255, 255, 255, 255), tick);
    }
  }
};

}  // namespace

std::unique_ptr<FieldLayer> make_pitch_control_layer() { return std::make_unique<PitchControlLayer>(); }

}  // namespace fieldlens::render
