// Iso-angle arcs (the paper's figure 6) in front of the goal the shooter attacks: every
// point of an arc sees the posts under the same visual angle alpha.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "app/render/field_layers.h"
#include "app/render/heatmap_inputs.h"
#include "model/iso_angle_arc.h"
#include "model/visual_angle.h"

namespace fieldlens::render {
namespace {

constexpr double kArcDegrees[] = {10, 20, 30, 45, 60, 90, 120};

class ArcsLayer final : public FieldLayer {
 public:
  std::string_view name() const override { return "arcs"; }
  void draw(const LayerContext& c) const override {
    if (!c.view.overlays[view::Overlay::Arcs]) return;
    const auto shooter = heatmap_shooter(c.world, c.field, c.types, c.view.selected);
    const model::Side side = shooter ? shooter->side : model::Side::Left;
    const double goal_x = model::attacked_goal_x(c.field, side);
    for (const double deg : kArcDegrees) {
      const model::IsoAngleArc arc = model::iso_angle_arc(c.field, goal_x, deg * std::numbers::pi / 180);
      for (const auto& line : model::iso_angle_arc_polylines(arc, c.field, goal_x, 96)) {
        for (std::size_t i = 1; i < line.size(); ++i)
          c.draw.AddLine(to_im(c.transform.to_screen(line[i - 1])), to_im(c.transform.to_screen(line[i])),
                         IM_COL32(255, 255, 255, 150), 1.0f);
        if (line.size() >= 2) {
          char label[16];
          std::snprintf(label, sizeof label, "%.0f", deg);
          c.draw.AddText(to_im(c.transform.to_screen(line[line.size() / 2])), IM_COL32(255, 255, 255, 220), label);
        }
      }
    }
    // The shooter's own angle, highlighted.
    if (shooter) {
      const model::Player& p = c.world.player(shooter->side, shooter->unum);
      const double alpha = model::visual_angle(p.position, model::goal_posts(c.field, goal_x));
      if (alpha > 1e-6 && alpha < std::numbers::pi - 1e-6) {
        const model::IsoAngleArc arc = model::iso_angle_arc(c.field, goal_x, alpha);
        for (const auto& line : model::iso_angle_arc_polylines(arc, c.field, goal_x, 96))
          for (std::size_t i = 1; i < line.size(); ++i)
            c.draw.AddLine(to_im(c.transform.to_screen(line[i - 1])), to_im(c.transform.to_screen(line[i])),
                           IM_COL32(255, 230, 80, 230), 2.0f);
      }
    }
  }
};

}  // namespace

std::unique_ptr<FieldLayer> make_arcs_layer() { return std::make_unique<ArcsLayer>(); }

}  // namespace fieldlens::render
