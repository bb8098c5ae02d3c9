#pragma once
// The model's numbers for one player of the (edited) world, as the inspector shows them:
// Model 1 at the player's position (d, alpha, f, f_max, xi, S), Model 2 for its own goal
// (D, the paper's gradient (4), the field gradient), Believe (5) to the ball holder, and the
// player's decision with explain()'s reason. A pure function, so tests check what the
// panel prints without pixels.
#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "model/field_geometry.h"
#include "model/formation.h"
#include "model/player_type.h"
#include "model/shot_evaluation.h"
#include "model/world_decisions.h"
#include "model/world_state.h"

namespace fieldlens::view {

struct PlayerAnalysis {
  model::ShotEvaluation shot;           // at the player's position, on the attacked goal
  double own_d = 0, own_alpha = 0;      // to its own goal (d in d_unit, alpha radians)
  double defensive = 0;                 // D, Model 2
  Eigen::Vector2d paper_gradient{0, 0};  // (dD/dd, dD/dalpha), formula (4)
  model::Vec2 field_gradient = model::Vec2::Zero();  // grad D per metre
  std::optional<model::PlayerRef> holder;             // the model's ball holder
  std::optional<double> believe;                      // to a teammate holder (else none)
  bool trusted = false;
  std::optional<model::PlayerDecision> decision;  // none without formations
  std::string reason;                             // explain(decision)
};

// None when `player` is not on the pitch of `world`; no decision when `formations` is null.
std::optional<PlayerAnalysis> analyse_player(const model::WorldState& world, const model::FieldGeometry& field,
                                             const model::PlayerTypes& types, model::PlayerRef player,
                                             double d_unit, const std::array<model::Formation, 2>* formations);

}  // namespace fieldlens::view
