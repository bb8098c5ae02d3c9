#include "model/ball_course.h"

#include <cmath>

namespace model {

double rolling_distance(const Ball& ball, double ball_decay) {
  if (!(ball_decay > 0 && ball_decay < 1)) ball_decay = kDefaultBallDecay;
  const double speed = ball.velocity.norm();
  return std::isfinite(speed) ? speed / (1 - ball_decay) : 0;
}

std::optional<Side> heading_into_goal(const Ball& ball, const FieldGeometry& field, double ball_decay) {
  const double vx = ball.velocity.x();
  if (!std::isfinite(vx) || vx == 0 || !std::isfinite(ball.position.x()) || !std::isfinite(ball.position.y()))
    return std::nullopt;
  const Side attacking = vx > 0 ? Side::Left : Side::Right;  // left attacks x = +pitch_length/2
  const double goal_x = attacked_goal_x(field, attacking);
  const double to_line = goal_x - ball.position.x();
  if (to_line * vx <= 0) return std::nullopt;  // behind the line already, or moving away
  const double t = to_line / vx;              // the course as position + t * velocity
  const Vec2 crossing = ball.position + t * ball.velocity;
  if (std::abs(crossing.y()) > field.goal_width / 2 + field.ball_size) return std::nullopt;
  if ((crossing - ball.position).norm() > rolling_distance(ball, ball_decay)) return std::nullopt;
  return attacking;
}

}  // namespace model
