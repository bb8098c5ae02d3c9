#pragma once
// What the Shooting_Success heatmap depends on, taken from one world (model-spec "The four
// inputs"). A pure function of (world, params, selection), so the GPU pass reruns only
// when this value changes.
#include <optional>
#include <vector>

#include "model/field_geometry.h"
#include "model/model_params.h"
#include "model/player.h"
#include "model/player_type.h"
#include "model/vec2.h"
#include "model/world_state.h"
#include "model/xg_field.h"
#include "model/xg_model.h"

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
  bool defensive = false;  // Defensive (Model 2) for the goal at goal_x instead of S; no xi
  // The fitted xG model's probability (model/xg_field.h) instead of S, with the opposing goalie.
  bool xg = false;
  std::optional<model::Vec2> goalie;
  double goalie_reach = 1.2;
  model::XgModel xg_model;
  bool log_scale = true;   // colour by log10 from kHeatmapLogMin to 0, else linearly from 0 to 1
  double opacity = 0.85;

  bool operator==(const HeatmapInputs&) const = default;
};

// The shooter: `selected` when it is on the pitch, else the model's ball holder (the
// possessing side's player nearest the ball); none when nobody is on the pitch.
std::optional<model::PlayerRef> heatmap_shooter(const model::WorldState& world,
                                                const model::FieldGeometry& field,
                                                const model::PlayerTypes& types,
                                                std::optional<model::PlayerRef> selected);

// Shooting_Success for heatmap_shooter with `params` (d_unit, press radius, xi rules, f
// override); none when nobody shoots.
std::optional<HeatmapInputs> heatmap_inputs(const model::WorldState& world,
                                            const model::FieldGeometry& field,
                                            const model::PlayerTypes& types,
                                            std::optional<model::PlayerRef> selected,
                                            const model::ModelParams& params);
// The same with the default parameters but `d_unit`.
std::optional<HeatmapInputs> heatmap_inputs(const model::WorldState& world,
                                            const model::FieldGeometry& field,
                                            const model::PlayerTypes& types,
                                            std::optional<model::PlayerRef> selected,
                                            double d_unit);

// The fitted xG field (model/xg_field.h) for the same shooter as heatmap_inputs, with `xg`.
std::optional<HeatmapInputs> xg_heatmap_inputs(const model::WorldState& world, const model::FieldGeometry& field,
                                               const model::PlayerTypes& types,
                                               std::optional<model::PlayerRef> selected,
                                               const model::ModelParams& params, const model::XgModel& xg);
// The xG field's shooter (model::xg_field) that `in` describes.
model::XgShooter xg_shooter_of(const HeatmapInputs& in);
// The pitch `in` covers, as the model's grids take it.
model::FieldGeometry heatmap_field_geometry(const HeatmapInputs& in);

// The side the Defensive field and the gradient arrows are for: the side not in possession;
// with nobody in possession, the selected player's side, else the left side.
model::Side defending_side(const model::WorldState& world, std::optional<model::PlayerRef> selected);
// Defensive (Model 2) for `side`'s own goal: shooter is {side, 0}, no opponents (no xi).
HeatmapInputs defensive_inputs(const model::FieldGeometry& field, model::Side side, const model::ModelParams& params);

// The model at one field point for the heatmap's inputs, as the hover tooltip shows it: the
// value drawn there (S or D) and what it is made of, in double precision.
struct HeatmapReadout {
  double value = 0;  // S, D for a Defensive heatmap, xG for the fitted model's
  double open_angle = 0;  // xG: radians of the mouth the goalie does not cover
  double d = 0;      // distance to the goal line in d_unit
  double alpha = 0;  // visual angle of the goal, radians
  int in_triangle = 0, pressing = 0;  // xi = in_triangle + pressing (S only)
  int xi() const { return in_triangle + pressing; }
};
HeatmapReadout heatmap_readout(const HeatmapInputs& inputs, const model::Vec2& point);

// Metres per heatmap texel: 0.1 m, so the default pitch is 1050 x 680 texels. While the
// game plays the inputs change every show, so the frame uses a 0.4 m grid (16x fewer
// fragments for llvmpipe: 263 x 170) and refines to 0.1 m as soon as it is paused.
inline constexpr double kHeatmapCell = 0.1;
inline constexpr double kHeatmapCellPlaying = 0.4;

}  // namespace fieldlens::render
