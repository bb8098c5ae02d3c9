// The pitch to scale from FieldGeometry: lines, centre circle, penalty and goal areas,
// goals, penalty spots and corner arcs; the grass is cleared by the host (field_layers.h).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/render/field_layers.h"

namespace fieldlens::render {
namespace {

constexpr ImU32 kLine = IM_COL32(240, 240, 240, 255);
constexpr ImU32 kGoal = IM_COL32(30, 30, 30, 255);

struct Pen {
  const view::FieldTransform& t;
  ImDrawList& d;
  float width;
  void line(model::Vec2 a, model::Vec2 b) const { d.AddLine(to_im(t.to_screen(a)), to_im(t.to_screen(b)), kLine, width); }
  void rect(model::Vec2 a, model::Vec2 b) const {
    line({a.x(), a.y()}, {b.x(), a.y()});
    line({b.x(), a.y()}, {b.x(), b.y()});
    line({b.x(), b.y()}, {a.x(), b.y()});
    line({a.x(), b.y()}, {a.x(), a.y()});
  }
  // An arc of the circle (centre, r) from a0 to a1 (field radians), as a polyline.
  void arc(model::Vec2 c, double r, double a0, double a1, int segments) const {
    model::Vec2 prev = c + r * model::Vec2(std::cos(a0), std::sin(a0));
    for (int i = 1; i <= segments; ++i) {
      const double a = a0 + (a1 - a0) * i / segments;
      const model::Vec2 next = c + r * model::Vec2(std::cos(a), std::sin(a));
      line(prev, next);
      prev = next;
    }
  }
};

class PitchLinesLayer final : public FieldLayer {
 public:
  std::string_view name() const override { return "pitch-lines"; }
  void draw(const LayerContext& c) const override {
    const auto& f = c.field;
    const double hl = f.pitch_length / 2, hw = f.pitch_width / 2;
    const float width = static_cast<float>(std::clamp(c.transform.to_screen_length(0.12), 1.0, 3.0));
    const Pen pen{c.transform, c.draw, width};
    pen.rect({-hl, -hw}, {hl, hw});
    pen.line({0, -hw}, {0, hw});
    const int circle_segments = 64;
    pen.arc({0, 0}, f.center_circle_radius, 0, 2 * std::numbers::pi, circle_segments);
    const double spot_r = std::max(1.5, c.transform.to_screen_length(0.15));
    c.draw.AddCircleFilled(to_im(c.transform.to_screen({0, 0})), static_cast<float>(spot_r), kLine);
    for (const double sx : {-1.0, 1.0}) {
      const double gx = sx * hl;
      // Penalty and goal areas.
      pen.rect({gx, -f.penalty_area_width / 2}, {gx - sx * f.penalty_area_length, f.penalty_area_width / 2});
      pen.rect({gx, -f.goal_area_width / 2}, {gx - sx * f.goal_area_length, f.goal_area_width / 2});
      // Penalty spot and the arc of the penalty area (radius 9.15 from the spot, outside the area).
      const model::Vec2 spot{gx - sx * f.penalty_spot_distance, 0};
      c.draw.AddCircleFilled(to_im(c.transform.to_screen(spot)), static_cast<float>(spot_r), kLine);
      const double dx = f.penalty_area_length - f.penalty_spot_distance;
      if (dx < f.center_circle_radius) {
        const double half = std::acos(dx / f.center_circle_radius);
        const double facing = sx > 0 ? std::numbers::pi : 0.0;
        pen.arc(spot, f.center_circle_radius, facing - half, facing + half, 24);
      }
      // Goal: the net behind the line.
      const model::Vec2 g0 = c.transform.to_screen({gx, -f.goal_width / 2});
      const model::Vec2 g1 = c.transform.to_screen({gx + sx * f.goal_depth, f.goal_width / 2});
      c.draw.AddRectFilled(to_im(g0.cwiseMin(g1)), to_im(g0.cwiseMax(g1)), kGoal);
      c.draw.AddRect(to_im(g0.cwiseMin(g1)), to_im(g0.cwiseMax(g1)), kLine, 0, 0, width);
      // Corner arcs.
      for (const double sy : {-1.0, 1.0}) {
        const model::Vec2 corner{gx, sy * hw};
        const double start = std::atan2(-sy, 0.0);  // pointing into the pitch along y
        const double toward_x = sx > 0 ? std::numbers::pi : 0.0;
        double a0 = start, a1 = toward_x;
        if (std::abs(a1 - a0) > std::numbers::pi) a1 += (a1 < a0 ? 2 : -2) * std::numbers::pi;
        pen.arc(corner, f.corner_arc_radius, a0, a1, 8);
      }
    }
  }
};

}  // namespace

FieldBackground field_background(const view::FieldTransform& t, const model::FieldGeometry& f) {
  const model::Vec2 a = t.to_screen({-f.pitch_length / 2, -f.pitch_width / 2});
  const model::Vec2 b = t.to_screen({f.pitch_length / 2, f.pitch_width / 2});
  const auto& vp = t.viewport();
  const model::Vec2 lo = a.cwiseMin(b).cwiseMax(vp.origin), hi = a.cwiseMax(b).cwiseMin(vp.origin + vp.size);
  FieldBackground bg;
  bg.x0 = static_cast<float>(lo.x());
  bg.y0 = static_cast<float>(lo.y());
  bg.x1 = static_cast<float>(hi.x());
  bg.y1 = static_cast<float>(hi.y());
  return bg;
}

PixelRect pitch_pixels(const FieldBackground& bg, float scale) {
  const auto px = [scale](float v) { return static_cast<int>(std::lround(v * scale)); };
  return {px(bg.x0), px(bg.y0), px(bg.x1), px(bg.y1)};
}

ScreenRect pitch_rect(const view::FieldTransform& t, const model::FieldGeometry& f) {
  const model::Vec2 a = t.to_screen({-f.pitch_length / 2, -f.pitch_width / 2});
  const model::Vec2 b = t.to_screen({f.pitch_length / 2, f.pitch_width / 2});
  const model::Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  return ScreenRect{static_cast<float>(lo.x()), static_cast<float>(lo.y()), static_cast<float>(hi.x()),
                    static_cast<float>(hi.y())};
}

std::unique_ptr<FieldLayer> make_pitch_lines_layer() { return std::make_unique<PitchLinesLayer>(); }

}  // namespace fieldlens::render
