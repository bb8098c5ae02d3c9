#pragma once
// Possession and the ball holder (model-spec "Decisions").
#include <optional>
#include <string>

#include "model/field_geometry.h"
#include "model/player.h"
#include "model/player_type.h"
#include "model/world_state.h"

namespace model {

enum class PossessionRule {
  None,          // nobody on the pitch
  Restart,       // a dead-ball mode names the side that restarts play
  OffenderMode,  // a mode names the offender / scorer: the other side has the ball
  NearestPlayer  // play_on, drop_ball, ...: the side of the player nearest the ball
};

struct Possession {
  std::optional<Side> side;
  PossessionRule rule = PossessionRule::None;
};

// The side whose play mode hands it the ball, or none for modes that do not (play_on, ...).
std::optional<Side> restart_side(PlayMode mode, PossessionRule* rule = nullptr);

// `last_kicker` breaks an exact tie of the nearest players (the side that kicked last);
// without it a tie goes to the left side.
Possession possession(const WorldState& world, std::optional<Side> last_kicker = std::nullopt);

struct BallHolder {
  PlayerRef player;
  double ball_distance = 0;
  double kickable_distance = 0;  // player_size + ball_size + kickable_margin of its type
  bool can_kick = false;
};

// The possessing side's on-pitch player nearest the ball (lowest unum on a tie).
std::optional<BallHolder> ball_holder(const WorldState& world, Side side,
                                      const FieldGeometry& field, const PlayerTypes& types);

// The type of `type_id`, the default type when unknown.
const PlayerType& player_type_of(int type_id, const PlayerTypes& types);

}  // namespace model
