// The decision model's overlays: grad D arrows (gradient), each player's decision
// (decisions), the formation zones of the selected side (zones) and who is trusted by
// Believe (trust). Each is a pure function of (world, geometry, types, view config).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/render/field_layers.h"
#include "app/render/heatmap_inputs.h"
#include "model/evaluation.h"
#include "model/formation.h"
#include "model/world_decisions.h"

namespace fieldlens::render {

std::vector<GradientArrow> gradient_arrows(const model::FieldGeometry& field, model::Side defending, double d_unit,
                                           double spacing) {
  std::vector<GradientArrow> arrows;
  const double goal_x = model::own_goal_x(field, defending);
  const double step = std::clamp(spacing, 0.5, 50.0);
  // Whole cells of `step` metres centred on the pitch: a spacing that does not divide the
  // pitch leaves an even margin.
  const int nx = std::max(1, static_cast<int>(field.pitch_length / step));
  const int ny = std::max(1, static_cast<int>(field.pitch_width / step));
  const double x0 = -(nx - 1) * step / 2, y0 = -(ny - 1) * step / 2;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const model::Vec2 p{x0 + i * step, y0 + j * step};
      const model::Vec2 g = model::field_gradient(p, field, goal_x, d_unit);
      const double n = g.norm();
      if (n <= 0 || !std::isfinite(n)) continue;
      // Direction to scale, strength as opacity on a log scale (grad D spans decades).
      const double strength = std::clamp((std::log10(n) + 5.0) / 4.0, 0.15, 1.0);
      arrows.push_back({p, p + g / n * (step * 0.7), strength});
    }
  return arrows;
}

namespace {

// llvmpipe pays per triangle: keep widths whole numbers (ImGui then draws an anti-aliased
// line as one textured quad instead of three) and, for the many arrows of a grid, draw the
// head without its anti-aliased fringe (one triangle instead of seven).
void arrow(ImDrawList& d, ImVec2 a, ImVec2 b, ImU32 colour, float width = 1.0f, bool smooth_head = true) {
  d.AddLine(a, b, colour, width);
  const float dx = b.x - a.x, dy = b.y - a.y, len = std::sqrt(dx * dx + dy * dy);
  if (len < 1e-3f) return;
  const float ux = dx / len, uy = dy / len, head = std::min(7.0f, len * 0.5f);
  const ImDrawListFlags flags = d.Flags;
  if (!smooth_head) d.Flags &= ~ImDrawListFlags_AntiAliasedFill;
  d.AddTriangleFilled(b, ImVec2(b.x - head * (ux - 0.5f * uy), b.y - head * (uy + 0.5f * ux)),
                      ImVec2(b.x - head * (ux + 0.5f * uy), b.y - head * (uy - 0.5f * ux)), colour);
  d.Flags = flags;
}

class GradientLayer final : public FieldLayer {
 public:
  std::string_view name() const override { return "gradient"; }
  void draw(const LayerContext& c) const override {
    if (!c.view.overlays[view::Overlay::Gradient]) return;
    const model::Side side = defending_side(c.world, c.view.selected);
    for (const GradientArrow& a : gradient_arrows(c.field, side, c.view.params.d_unit, c.view.overlay_options.gradient_spacing))
      arrow(c.draw, to_im(c.transform.to_screen(a.base)), to_im(c.transform.to_screen(a.tip)),
            IM_COL32(120, 200, 255, static_cast<int>(255 * a.strength)), 1.0f, false);
  }
};

class DecisionsLayer final : public FieldLayer {
 public:
  std::string_view name() const override { return "decisions"; }
  void draw(const LayerContext& c) const override {
    if (!c.view.overlays[view::Overlay::Decisions]) return;
    const auto* formations = formations_for(c.view);
    if (!formations) return;
    const model::ModelParams params = view::model_params(c.view);
    const model::WorldDecisions all = model::decide_all(c.world, c.field, c.types, *formations, params);
    for (const model::PlayerDecision& d : all.players) {
      const model::Player& p = c.world.player(d.player.side, d.player.unum);
      const ImVec2 s = to_im(c.transform.to_screen(p.position));
      char label[48] = "";
      if (d.offense) {
        static constexpr const char* kNames[] = {"shoot", "pass", "dribble", "hold"};
        std::snprintf(label, sizeof label, "%s S=%.3f", kNames[static_cast<int>(d.offense->action)], d.offense->own.s);
        arrow(c.draw, s, to_im(c.transform.to_screen(d.offense->target)), IM_COL32(255, 255, 120, 255), 2.0f);
      } else if (d.defense) {
        static constexpr ImU32 kColours[] = {IM_COL32(255, 80, 80, 220), IM_COL32(255, 170, 60, 220),
                                             IM_COL32(200, 200, 200, 160)};
        arrow(c.draw, s, to_im(c.transform.to_screen(d.defense->target)), kColours[static_cast<int>(d.defense->action)]);
        if (d.defense->action == model::DefensiveAction::Trace) std::snprintf(label, sizeof label, "trace");
      } else if (d.support) {
        std::snprintf(label, sizeof label, "%.3f", d.support->s);
      }
      if (label[0]) c.draw.AddText(ImVec2(s.x + 8, s.y + 4), IM_COL32(255, 255, 255, 230), label);
    }
  }
};

class ZonesLayer final : public FieldLayer {
 public:
  std::string_view name() const override { return "zones"; }
  void draw(const LayerContext& c) const override {
    if (!c.view.overlays[view::Overlay::Zones]) return;
    const auto* formations = formations_for(c.view);
    if (!formations) return;
    const model::Side side = c.view.selected ? c.view.selected->side : model::Side::Left;
    const model::Formation* formation = &(*formations)[static_cast<std::size_t>(model::side_index(side))];
    const double l = c.field.pitch_length, w = c.field.pitch_width;
    const double cw = l / formation->columns, rh = w / formation->rows;
    // The grid in the left side's frame, turned by 180 degrees for the right side.
    const double sign = side == model::Side::Left ? 1.0 : -1.0;
    const auto cell_rect = [&](int column, int row) {
      const model::Vec2 a = sign * model::Vec2(-l / 2 + column * cw, -w / 2 + row * rh);
      const model::Vec2 b = sign * model::Vec2(-l / 2 + (column + 1) * cw, -w / 2 + (row + 1) * rh);
      const model::Vec2 sa = c.transform.to_screen(a), sb = c.transform.to_screen(b);
      return std::pair{to_im(sa.cwiseMin(sb)), to_im(sa.cwiseMax(sb))};
    };
    std::optional<model::ZoneCell> main;
    if (c.view.selected) main = formation->role(c.view.selected->unum).zone;
    for (int col = 0; col < formation->columns; ++col)
      for (int row = 0; row < formation->rows; ++row) {
        const auto [a, b] = cell_rect(col, row);
        if (main) {
          const int dist = model::zone_distance(*main, model::ZoneCell{col, row});
          if (dist == 0) c.draw.AddRectFilled(a, b, IM_COL32(255, 255, 255, 60));
          else if (dist == 1) c.draw.AddRectFilled(a, b, IM_COL32(255, 255, 255, 25));
        }
        c.draw.AddRect(a, b, IM_COL32(255, 255, 255, 90));
      }
    for (int unum = 1; unum <= 11; ++unum) {
      const ImVec2 h = to_im(c.transform.to_screen(model::home_position(unum, side, *formation, c.field)));
      c.draw.AddLine(ImVec2(h.x - 4, h.y - 4), ImVec2(h.x + 4, h.y + 4), team_colour(side, unum == 1), 2.0f);
      c.draw.AddLine(ImVec2(h.x - 4, h.y + 4), ImVec2(h.x + 4, h.y - 4), team_colour(side, unum == 1), 2.0f);
    }
  }
};

class TrustLayer final : public FieldLayer {
 public:
  std::string_view name() const override { return "trust"; }
  void draw(const LayerContext& c) const override {
    if (!c.view.overlays[view::Overlay::Trust]) return;
    const auto who = heatmap_shooter(c.world, c.field, c.types, c.view.selected);
    if (!who) return;
    const model::ModelParams params = view::model_params(c.view);
    const model::Player& p = c.world.player(who->side, who->unum);
    const ImVec2 s = to_im(c.transform.to_screen(p.position));
    // Believe(d) >= threshold  <=>  d <= 1 / sqrt(threshold).
    const double reach = 1.0 / std::sqrt(params.trust_threshold);
    c.moving.AddCircle(s, static_cast<float>(c.transform.to_screen_length(reach)), IM_COL32(180, 255, 180, 160), 96, 2.0f);
    for (const model::Player& t : c.world.side_players(p.side)) {
      if (!t.on_pitch() || t.unum == p.unum) continue;
      const bool ok = model::trusted(model::believe((t.position - p.position).norm()), params.trust_threshold);
      c.moving.AddLine(s, to_im(c.transform.to_screen(t.position)),
                     ok ? IM_COL32(120, 255, 120, 120) : IM_COL32(255, 90, 90, 120), 1.0f);
    }
  }
};

}  // namespace

std::unique_ptr<FieldLayer> make_gradient_layer() { return std::make_unique<GradientLayer>(); }
std::unique_ptr<FieldLayer> make_decisions_layer() { return std::make_unique<DecisionsLayer>(); }
std::unique_ptr<FieldLayer> make_zones_layer() { return std::make_unique<ZonesLayer>(); }
std::unique_ptr<FieldLayer> make_trust_layer() { return std::make_unique<TrustLayer>(); }

}  // namespace fieldlens::render
