#pragma once
// Shooting_Success of one point with every input that made it (for reports and eval).
#include <span>
#include <vector>

#include "model/field_geometry.h"
#include "model/interference.h"
#include "model/model_params.h"
#include "model/world_state.h"

namespace model {

struct ShotEvaluation {
  Vec2 point = Vec2::Zero();
  double goal_x = 0;  // the attacked goal line
  double d = 0;       // in d_unit
  double alpha = 0;   // radians
  Interference interference;
  KickAbility kick;
  double s = 0;  // Shooting_Success, Model 1
};

// Model 1 at `point` for a shooter of `attacking` with `kick`, xi from `opponents`.
ShotEvaluation evaluate_shot(const Vec2& point, Side attacking, const KickAbility& kick,
                             std::span<const Vec2> opponents, const FieldGeometry& field,
                             const ModelParams& params);

// Positions of `side`'s on-pitch players.
std::vector<Vec2> on_pitch_positions(const WorldState& world, Side side);

}  // namespace model
