#pragma once
// The defensive chain of a player whose side does not have the ball (section 6.2):
// trace the ball, else move along grad Defensive, else go home.
#include <optional>

#include "model/formation.h"
#include "model/model_params.h"
#include "model/possession.h"

namespace model {

enum class DefensiveAction { Trace, Gradient, Home };

struct DefensiveDecision {
  DefensiveAction action = DefensiveAction::Home;
  PlayerRef player;
  Vec2 position = Vec2::Zero();
  ZoneCell home_zone;                       // the player's main area
  std::optional<PlayerRef> opponent_holder;
  std::optional<ZoneCell> holder_zone;      // the opponent holder's cell, in our frame
  int holder_zone_distance = -1;            // 0 main area, 1 assistant area, -1 no holder
  bool opponent_attacking = false;          // opponent has the ball and it is in our half
  double own_goal_x = 0;
  double d = 0;          // to the own goal, in d_unit
  double alpha = 0;      // to the own goal
  double defensive = 0;  // Model 2
  Vec2 gradient = Vec2::Zero();  // field-space grad D at the position (own goal)
  Vec2 target = Vec2::Zero();    // ball, gradient step or home position
};

// `opponent_holder`: the ball holder of the side in possession when that is the opponent.
DefensiveDecision defensive_decision(const WorldState& world, const Player& player,
                                     const std::optional<BallHolder>& opponent_holder,
                                     const Formation& formation, const FieldGeometry& field,
                                     const ModelParams& params);

}  // namespace model
