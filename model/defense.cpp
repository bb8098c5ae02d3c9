#include "model/defense.h"

#include "model/evaluation.h"
#include "model/visual_angle.h"

namespace model {

DefensiveDecision defensive_decision(const WorldState& world, const Player& player,
                                     const std::optional<BallHolder>& opponent_holder,
                                     const Formation& formation, const FieldGeometry& field,
                                     const ModelParams& params) {
  DefensiveDecision out;
  out.player = player.ref();
  out.position = player.position;
  out.home_zone = formation.role(player.unum).zone;
  out.own_goal_x = own_goal_x(field, player.side);
  out.d = goal_line_distance(player.position.x(), out.own_goal_x, params.d_unit);
  out.alpha = visual_angle(player.position, goal_posts(field, out.own_goal_x));
  out.defensive = defensive(out.d, out.alpha);
  out.gradient = field_gradient(player.position, field, out.own_goal_x, params.d_unit);

  if (opponent_holder) {
    out.opponent_holder = opponent_holder->player;
    const Player& holder = world.player(opponent_holder->player.side, opponent_holder->player.unum);
    out.holder_zone = zone_of(holder.position, player.side, formation, field);
    out.holder_zone_distance = zone_distance(*out.holder_zone, out.home_zone);
    // "In our half": the ball is on the side of the centre line of our own goal.
    out.opponent_attacking = world.ball.position.x() * out.own_goal_x > 0;
  }

  if (out.holder_zone_distance >= 0 && out.holder_zone_distance <= 1) {
    out.action = DefensiveAction::Trace;
    out.target = world.ball.position;
  } else if (out.opponent_attacking) {
    out.action = DefensiveAction::Gradient;
    const double norm = out.gradient.norm();
    out.target = norm > 0 ? Vec2(player.position + params.gradient_step * out.gradient / norm)
                          : player.position;
  } else {
    out.action = DefensiveAction::Home;
    out.target = home_position(player.unum, player.side, formation, field);
  }
  return out;
}

}  // namespace model
