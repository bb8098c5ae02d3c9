#pragma once
// Dominant region and pitch control over the pitch, from the reach-time model
// (model/reach_time.h, docs/pitch-control.md): per point, who is there first, by how much, and
// P(the attacking side controls the ball there). Double precision: the CPU reference of the
// GPU overlays and what decide's controlled_area sums.
#include <numbers>
#include <span>
#include <vector>

#include "model/field_geometry.h"
#include "model/player.h"
#include "model/player_type.h"
#include "model/reach_time.h"
#include "model/world_state.h"

namespace model {

// A side whose players are all off the pitch arrives at this many cycles (never, in effect):
// the margins stay finite, and the GPU uses the same number.
inline constexpr double kNeverCycles = 1000;
// The logistic's scale s in cycles: sqrt(3)/pi * sigma for sigma = 4.5 cycles (0.45 s, Spearman
// 2018's arrival-time spread), so the difference has a logistic of standard deviation sigma.
inline constexpr double kPitchControlScale = 1.7320508075688772 / std::numbers::pi * 4.5;
// decide's controlled_area grid, metres per cell.
inline constexpr double kControlledAreaCell = 0.25;

struct SideRunner {
  PlayerRef player;
  Runner runner;
  bool operator==(const SideRunner&) const = default;
};
// The players on the pitch, left 1..11 then right 1..11.
std::vector<SideRunner> side_runners(const WorldState& world, const PlayerTypes& types,
                                     const ReachParams& params = {});

struct Arrival {
  double left = kNeverCycles;   // the left side's first player there, cycles
  double right = kNeverCycles;
  int first = -1;               // index of the first player there overall (lowest index on a tie); -1: nobody
  // Positive: the left side is there first, by this many cycles.
  double margin() const { return right - left; }
};
Arrival arrival_at(std::span<const SideRunner> runners, const Vec2& point);

// P(`attacking` controls the ball at the point) = 1 / (1 + exp(-(t_defending - t_attacking) / scale)).
double control_probability(const Arrival& arrival, Side attacking, double scale = kPitchControlScale);

// The side the pitch control is for: the side in possession (model-spec "Decisions"), else left.
Side attacking_side(const WorldState& world);

// Values at the texel centres of the heatmap's grid: width = round(pitch_length / cell) texels,
// row j at y = -pitch_width/2 + (j + 0.5) * cell_y, row-major.
struct FieldGrid {
  int width = 0, height = 0;
  double cell_x = 0, cell_y = 0;
  std::vector<double> values;
  Vec2 centre(int i, int j, const FieldGeometry& field) const;
};
FieldGrid empty_field_grid(const FieldGeometry& field, double cell);
// Arrival::margin() per texel (cycles; positive where the left side is first).
FieldGrid dominance_grid(std::span<const SideRunner> runners, const FieldGeometry& field, double cell);
FieldGrid pitch_control_grid(std::span<const SideRunner> runners, const FieldGeometry& field, double cell,
                             Side attacking, double scale = kPitchControlScale);

// Each runner's dominant area in m^2 (the cells he reaches first, times the cell's area), in the
// runners' order; over all of them they add up to the pitch's area when anyone is on it.
std::vector<double> controlled_areas(std::span<const SideRunner> runners, const FieldGeometry& field,
                                     double cell = kControlledAreaCell);

}  // namespace model
