// Iso-angle arcs (the paper's figure 6) in front of the goal the shooter attacks: every
// point of an arc sees the posts under the same visual angle alpha. With the Defensive
// heatmap on, the defending side's own goal gets its arcs too.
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

void add_goal_arcs(std::vector<DrawnArc>& out, const model::FieldGeometry& field, double goal_x, ArcKind kind) {
  for (const double deg : kArcDegrees) {
    const double alpha = deg * std::numbers::pi / 180;
    const model::IsoAngleArc arc = model::iso_angle_arc(field, goal_x, alpha);
    for (auto& line : model::iso_angle_arc_polylines(arc, field, goal_x, 96))
      if (line.size() >= 2) out.push_back({kind, goal_x, alpha, std::move(line)});
  }
}

ImU32 colour_of(ArcKind kind) {
  switch (kind) {
    case ArcKind::Attacked: return IM_COL32(255, 255, 255, 150);
    case ArcKind::Shooter: return IM_COL32(255, 230, 80, 230);
    case ArcKind::OwnGoal: return IM_COL32(150, 210, 255, 150);
  }
  return IM_COL32(255, 255, 255, 150);
}

class ArcsLayer final : public FieldLayer {
 public:
  std::string_view name() const override { return "arcs"; }
  void draw(const LayerContext& c) const override {
    if (!c.view.overlays[view::Overlay::Arcs]) return;
    const bool own_goal = c.view.overlays[view::Overlay::Heatmap] &&
                          c.view.overlay_options.heatmap_field == view::HeatmapField::Defensive;
    for (const DrawnArc& arc : drawn_arcs(c.world, c.field, c.types, c.view.selected, own_goal)) {
      const float width = arc.kind == ArcKind::Shooter ? 2.0f : 1.0f;
      ImDrawList& d = arc.kind == ArcKind::Shooter ? c.moving : c.draw;
      for (std::size_t i = 1; i < arc.points.size(); ++i)
        d.AddLine(to_im(c.transform.to_screen(arc.points[i - 1])), to_im(c.transform.to_screen(arc.points[i])),
                       colour_of(arc.kind), width);
      if (arc.kind != ArcKind::Shooter) {
        char label[16];
        std::snprintf(label, sizeof label, "%.0f", arc.alpha * 180 / std::numbers::pi);
        c.draw.AddText(to_im(c.transform.to_screen(arc.points[arc.points.size() / 2])), IM_COL32(255, 255, 255, 220),
                       label);
      }
    }
  }
};

}  // namespace

std::vector<DrawnArc> drawn_arcs(const model::WorldState& world, const model::FieldGeometry& field,
                                 const model::PlayerTypes& types, std::optional<model::PlayerRef> selected,
                                 bool own_goal) {
  std::vector<DrawnArc> out;
  const auto shooter = heatmap_shooter(world, field, types, selected);
  const model::Side side = shooter ? shooter->side : model::Side::Left;
  const double goal_x = model::attacked_goal_x(field, side);
  add_goal_arcs(out, field, goal_x, ArcKind::Attacked);
  if (own_goal) add_goal_arcs(out, field, model::own_goal_x(field, defending_side(world, selected)), ArcKind::OwnGoal);
  // The shooter's own angle, highlighted.
  if (shooter) {
    const model::Player& p = world.player(shooter->side, shooter->unum);
    const double alpha = model::visual_angle(p.position, model::goal_posts(field, goal_x));
    if (alpha > 1e-6 && alpha < std::numbers::pi - 1e-6) {
      const model::IsoAngleArc arc = model::iso_angle_arc(field, goal_x, alpha);
      for (auto& line : model::iso_angle_arc_polylines(arc, field, goal_x, 96))
        if (line.size() >= 2) out.push_back({ArcKind::Shooter, goal_x, alpha, std::move(line)});
    }
  }
  return out;
}

std::unique_ptr<FieldLayer> make_arcs_layer() { return std::make_unique<ArcsLayer>(); }

}  // namespace fieldlens::render
