#pragma once
// The whole-world entry point: possession, the ball holder and one decision per on-pitch
// player (holder: shoot / pass / dribble / hold; teammates: support with their own S;
// the other side: trace / gradient / home).
#include <array>
#include <optional>
#include <vector>

#include "model/defense.h"
#include "model/offense.h"

namespace model {

enum class DecisionRole { Holder, Support, Defender };

struct PlayerDecision {
  PlayerRef player;
  DecisionRole role = DecisionRole::Support;
  std::optional<OffensiveDecision> offense;  // Holder
  std::optional<ShotEvaluation> support;     // Support: the S it would broadcast
  std::optional<DefensiveDecision> defense;  // Defender
};

struct WorldDecisions {
  Possession possession;
  std::optional<BallHolder> holder;
  std::vector<PlayerDecision> players;  // on-pitch players, left 1..11 then right 1..11

  const PlayerDecision* find(PlayerRef player) const;
};

// `formations` by side_index (left, right). A tie for the nearest player goes to the side
// whose player has the kick bit set in this show (the left side when none or both).
WorldDecisions decide_all(const WorldState& world, const FieldGeometry& field,
                          const PlayerTypes& types, const std::array<Formation, 2>& formations,
                          const ModelParams& params);

}  // namespace model
