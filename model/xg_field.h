#pragma once
// The fitted xG model (xg_model.h) as a field over the pitch: at each point, the probability
// that a shot from there scores, for a shooter of one side against the opponents and the
// goalie where they stand now. A point has no ball course, so the goalie's distance to the
// shot line is taken to the line from the point to the goal mouth's centre. Pure.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "model/calibration.h"
#include "model/field_geometry.h"
#include "model/model_params.h"
#include "model/shooting_grid.h"
#include "model/side.h"
#include "model/vec2.h"
#include "model/world_state.h"
#include "model/xg_model.h"

namespace model {

struct XgShooter {
  Side attacking = Side::Left;
  std::vector<Vec2> opponents;  // on the pitch, the goalie included (they give xi)
  std::optional<Vec2> goalie;   // the opposing goalie, when on the pitch
  double goalie_reach = 1.2;    // server::catchable_area_l
  ModelParams params;           // d_unit and the xi rules
  bool operator==(const XgShooter&) const = default;
};

// `attacking`'s shot from anywhere in `world`: the other side's on-pitch players and goalie.
XgShooter xg_shooter(const WorldState& world, Side attacking, const ModelParams& params, double goalie_reach = 1.2);

// The features of a shot from `point` as `fieldlens analyse` records them (shot_sample), f and
// f_max left at 1 (the xG model does not read them).
ShotSample xg_sample_at(const Vec2& point, const FieldGeometry& field, const XgShooter& shooter);
double xg_at(const XgModel& model, const Vec2& point, const FieldGeometry& field, const XgShooter& shooter);

// xg_at at every cell centre of `spec`, into `out` (rows x columns, as ShootingGrid's arrays).
void xg_grid(const XgModel& model, const GridSpec& spec, const FieldGeometry& field, const XgShooter& shooter,
             Eigen::ArrayXXf& out);

}  // namespace model
