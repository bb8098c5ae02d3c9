#include "model/possession.h"

#include <cmath>
#include <limits>

namespace model {

std::optional<Side> restart_side(PlayMode mode, PossessionRule* rule) {
  const std::optional<Side> named = play_mode_side(mode);
  if (!named) return std::nullopt;
  const auto set = [rule](PossessionRule r) {
    if (rule) *rule = r;
  };
  switch (mode) {
    case PlayMode::KickOff_Left: case PlayMode::KickOff_Right:
    case PlayMode::KickIn_Left: case PlayMode::KickIn_Right:
    case PlayMode::FreeKick_Left: case PlayMode::FreeKick_Right:
    case PlayMode::IndFreeKick_Left: case PlayMode::IndFreeKick_Right:
    case PlayMode::CornerKick_Left: case PlayMode::CornerKick_Right:
    case PlayMode::GoalKick_Left: case PlayMode::GoalKick_Right:
    case PlayMode::PenaltyKick_Left: case PlayMode::PenaltyKick_Right:
    case PlayMode::PenaltySetup_Left: case PlayMode::PenaltySetup_Right:
    case PlayMode::PenaltyReady_Left: case PlayMode::PenaltyReady_Right:
    case PlayMode::PenaltyTaken_Left: case PlayMode::PenaltyTaken_Right:
      set(PossessionRule::Restart);
      return named;
    case PlayMode::Foul_Charge_Left: case PlayMode::Foul_Charge_Right:
    case PlayMode::Foul_Push_Left: case PlayMode::Foul_Push_Right:
    case PlayMode::Foul_MultipleAttacker_Left: case PlayMode::Foul_MultipleAttacker_Right:
    case PlayMode::Foul_BallOut_Left: case PlayMode::Foul_BallOut_Right:
    case PlayMode::OffSide_Left: case PlayMode::OffSide_Right:
    case PlayMode::Back_Pass_Left: case PlayMode::Back_Pass_Right:
    case PlayMode::Free_Kick_Fault_Left: case PlayMode::Free_Kick_Fault_Right:
    case PlayMode::CatchFault_Left: case PlayMode::CatchFault_Right:
    case PlayMode::Illegal_Defense_Left: case PlayMode::Illegal_Defense_Right:
    case PlayMode::AfterGoal_Left: case PlayMode::AfterGoal_Right:
      set(PossessionRule::OffenderMode);
      return opponent(*named);
    default:
      return std::nullopt;  // penalty_miss_X / penalty_score_X: the nearest player
  }
}

namespace {
// Non-finite positions (a broken show) count as infinitely far.
double ball_distance_squared(const Player& p, const WorldState& world) {
  const double d2 = (p.position - world.ball.position).squaredNorm();
  return std::isfinite(d2) ? d2 : std::numeric_limits<double>::infinity();
}
}  // namespace

Possession possession(const WorldState& world, std::optional<Side> last_kicker) {
  PossessionRule rule = PossessionRule::None;
  if (const auto side = restart_side(world.play_mode, &rule)) return {side, rule};

  constexpr double kFar = std::numeric_limits<double>::infinity();
  std::array<double, 2> nearest = {kFar, kFar};
  bool anyone = false;
  for (const Player& p : world.players) {
    if (!p.on_pitch()) continue;
    anyone = true;
    const double d2 = ball_distance_squared(p, world);
    double& best = nearest[side_index(p.side)];
    if (d2 < best) best = d2;
  }
  if (!anyone) return {std::nullopt, PossessionRule::None};
  const double left = nearest[side_index(Side::Left)];
  const double right = nearest[side_index(Side::Right)];
  if (left < right) return {Side::Left, PossessionRule::NearestPlayer};
  if (right < left) return {Side::Right, PossessionRule::NearestPlayer};
  return {last_kicker.value_or(Side::Left), PossessionRule::NearestPlayer};
}

const PlayerType& player_type_of(int type_id, const PlayerTypes& types) {
  for (const PlayerType& t : types)
    if (t.id == type_id) return t;
  static const PlayerType kDefault = default_player_type();
  return kDefault;
}

std::optional<BallHolder> ball_holder(const WorldState& world, Side side,
                                      const FieldGeometry& field, const PlayerTypes& types) {
  std::optional<BallHolder> holder;
  for (const Player& p : world.side_players(side)) {
    if (!p.on_pitch()) continue;
    const double distance = std::sqrt(ball_distance_squared(p, world));
    if (holder && !(distance < holder->ball_distance)) continue;
    const PlayerType& type = player_type_of(p.type_id, types);
    BallHolder h;
    h.player = p.ref();
    h.ball_distance = distance;
    h.kickable_distance = type.player_size + field.ball_size + type.kickable_margin;
    h.can_kick = distance <= h.kickable_distance;
    holder = h;
  }
  return holder;
}

}  // namespace model
