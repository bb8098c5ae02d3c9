#include "model/pitch_control.h"

#include <algorithm>
#include <cmath>

#include "model/possession.h"

namespace model {

std::vector<SideRunner> side_runners(const WorldState& world, const PlayerTypes& types, const ReachParams& params) {
  std::vector<SideRunner> out;
  for (const Player& p : world.players)
    if (p.on_pitch()) out.push_back({p.ref(), runner_of(p, types, params)});
  return out;
}

Arrival arrival_at(std::span<const SideRunner> runners, const Vec2& point) {
  Arrival a;
  double best = kNeverCycles;
  for (std::size_t i = 0; i < runners.size(); ++i) {
    const Runner& r = runners[i].runner;
    double& side = runners[i].player.side == Side::Left ? a.left : a.right;
    // The run at full speed without a turn bounds his time from below: when even that is no
    // better than his side's best (so than the first's), he changes nothing (as the shader skips him).
    if (std::max(0.0, (point - r.position).norm() - r.reach) / r.run_speed >= side) continue;
    const double t = reach_time(r, point);
    side = std::min(side, t);
    if (a.first < 0 || t < best) {
      best = t;
      a.first = static_cast<int>(i);
    }
  }
  return a;
}

double control_probability(const Arrival& a, Side attacking, double scale) {
  const double lead = attacking == Side::Left ? a.margin() : -a.margin();  // t_defending - t_attacking
  return 1.0 / (1.0 + std::exp(-lead / scale));
}

Side attacking_side(const WorldState& world) { return possession(world).side.value_or(Side::Left); }

Vec2 FieldGrid::centre(int i, int j, const FieldGeometry& field) const {
  return {-field.pitch_length / 2 + (i + 0.5) * cell_x, -field.pitch_width / 2 + (j + 0.5) * cell_y};
}

FieldGrid empty_field_grid(const FieldGeometry& field, double cell) {
  FieldGrid g;
  g.width = std::clamp(static_cast<int>(std::lround(field.pitch_length / cell)), 1, 4096);
  g.height = std::clamp(static_cast<int>(std::lround(field.pitch_width / cell)), 1, 4096);
  g.cell_x = field.pitch_length / g.width;
  g.cell_y = field.pitch_width / g.height;
  g.values.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), 0.0);
  return g;
}

namespace {

template <class Value>
FieldGrid fill_grid(const FieldGeometry& field, double cell, Value value) {
  FieldGrid g = empty_field_grid(field, cell);
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i)
      g.values[static_cast<std::size_t>(j) * static_cast<std::size_t>(g.width) + static_cast<std::size_t>(i)] =
          value(g.centre(i, j, field));
  return g;
}

}  // namespace

FieldGrid dominance_grid(std::span<const SideRunner> runners, const FieldGeometry& field, double cell) {
  return fill_grid(field, cell, [&](const Vec2& p) { return arrival_at(runners, p).margin(); });
}

FieldGrid pitch_control_grid(std::span<const SideRunner> runners, const FieldGeometry& field, double cell,
                             Side attacking, double scale) {
  return fill_grid(field, cell,
                   [&](const Vec2& p) { return control_probability(arrival_at(runners, p), attacking, scale); });
}

std::vector<double> controlled_areas(std::span<const SideRunner> runners, const FieldGeometry& field, double cell) {
  std::vector<double> areas(runners.size(), 0.0);
  const FieldGrid g = empty_field_grid(field, cell);
  const double cell_area = g.cell_x * g.cell_y;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const int first = arrival_at(runners, g.centre(i, j, field)).first;
      if (first >= 0) areas[static_cast<std::size_t>(first)] += cell_area;
    }
  return areas;
}

}  // namespace model
