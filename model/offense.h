#pragma once
// The ball holder's offensive chain (section 5.1): shoot, else pass, else dribble, else hold.
#include <optional>
#include <vector>

#include "model/possession.h"
#include "model/shot_evaluation.h"

namespace model {

enum class OffensiveAction { Shoot, Pass, Dribble, Hold };

struct PassCandidate {
  PlayerRef teammate;
  ShotEvaluation shot;   // the S the teammate would broadcast with say
  double distance = 0;   // holder to teammate
  double believe = 0;    // Model 3 of that distance
  bool trusted = false;  // believe >= trust_threshold
  bool sees_opponent = false;  // an opponent inside its view cone (else it keeps quiet)
  bool better = false;         // its S is above the holder's
  bool eligible() const { return trusted && sees_opponent && better; }
};

struct DribbleCandidate {
  Vec2 point = Vec2::Zero();
  bool inside_pitch = false;
  ShotEvaluation shot;  // only meaningful when inside_pitch
};

struct OffensiveDecision {
  OffensiveAction action = OffensiveAction::Hold;
  BallHolder holder;
  ShotEvaluation own;
  double shoot_threshold = 0.6;
  double trust_threshold = 0;
  std::vector<PassCandidate> passes;  // every on-pitch teammate, in unum order
  std::vector<DribbleCandidate> dribbles;
  std::optional<std::size_t> chosen_pass;     // index into passes
  std::optional<std::size_t> chosen_dribble;  // index into dribbles (the best inside the pitch)
  Vec2 target = Vec2::Zero();  // goal centre, teammate, dribble point or own position
};

// True when an on-pitch opponent lies within `viewer`'s view cone (body + neck, the show's
// view width, any distance).
bool sees_an_opponent(const Player& viewer, const WorldState& world);

OffensiveDecision offensive_decision(const WorldState& world, const BallHolder& holder,
                                     const FieldGeometry& field, const PlayerTypes& types,
                                     const ModelParams& params);

}  // namespace model
