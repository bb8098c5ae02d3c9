#pragma once
// What the Shooting_Success heatmap depends on, taken from one world (model-spec "The four
// inputs"). A pure function of (world, params, selection), so the GPU pass reruns only
// when this value changes.
#include <optional>
#include <vector>

#include "model/field_geometry.h"
#include "model/player.h"
#include "model/player_type.h"
#include "model/vec2.h"
#include "model/world_state.h"

namespace fieldlens::render {

struct HeatmapInputs {
  model::PlayerRef shooter;
  double goal_x = 52.5;
  model::Vec2 post1{52.5, -7.01};
  model::Vec2 post2{52.5, 7.01};
  double pitch_length = 105;
  double pitch_width = 68;
  double f = 1;
  double f_max = 1;
  double d_unit = 1;
  double press_radius = 2.0;
  bool count_triangle = true;
  bool count_press = true;
  std::vector<model::Vec2> opponents;  // on the pitch, goalie included (at most 11)
  double cell = 0.1;                   // metres per texel (kHeatmapCell; coarser while playing)

  bool operator==(const HeatmapInputs&) const = default;
};

// The shooter: `selected` when it is on the pitch, else the model's ball holder (the
// possessing side's player nearest the ball); none when nobody is on the pitch.
std::optional<model::PlayerRef> heatmap_shooter(const model::WorldState& world,
                                                const model::FieldGeometry& field,
                                                const model::PlayerTypes& types,
                                                std::optional<model::PlayerRef> selected);

std::optional<HeatmapInputs> heatmap_inputs(const model::WorldState& world,
                                            const model::FieldGeometry& field,
                                            const model::PlayerTypes& types,
                                            std::optional<model::PlayerRef> selected,
                                            double d_unit);

// Metres per heatmap texel: 0.1 m, so the default pitch is 1050 x 680 texels. While the
// game plays the inputs change every show, so the frame uses a 0.2 m grid (4x fewer
// fragments for llvmpipe) and goes back to 0.1 m when paused.
inline constexpr double kHeatmapCell = 0.1;
inline constexpr double kHeatmapCellPlaying = 0.2;

}  // namespace fieldlens::render
