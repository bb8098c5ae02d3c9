#include "model/evaluation.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "model/visual_angle.h"

namespace model {

double shooting_success(double d, double alpha, double f, double f_max, int xi) {
  const double a = alpha / (std::numbers::pi * (1 + d) * (1 + d));
  const double ratio = f_max > 0 ? f / f_max : 1.0;  // a broken player_type: no kick term
  const double b = ratio * alpha / ((1 + d) * std::numbers::pi);
  return (a + b * (1 - a)) / (1 + xi);
}

double defensive(double d, double alpha) {
  return alpha / (std::numbers::pi * (1 + d) * (1 + d));
}

Eigen::Vector2d paper_gradient(double d, double alpha) {
  const double one_d = 1 + d;
  return {-2 * alpha / (std::numbers::pi * one_d * one_d * one_d),
          1 / (std::numbers::pi * one_d * one_d)};
}

Vec2 field_gradient(const Vec2& point, const FieldGeometry& field, double goal_x, double d_unit) {
  const GoalPosts posts = goal_posts(field, goal_x);
  const Vec2 a = posts.first - point;
  const Vec2 b = posts.second - point;
  const double cross = a.x() * b.y() - a.y() * b.x();
  const double ra2 = a.squaredNorm();
  const double rb2 = b.squaredNorm();
  Vec2 grad_alpha = Vec2::Zero();
  if (cross != 0 && ra2 > 0 && rb2 > 0) {
    // theta_p = atan2(p_y - y, p_x - x): grad theta_p = (p_y - y, -(p_x - x)) / r_p^2;
    // alpha = sign(a x b) (theta_b - theta_a).
    const Vec2 grad_theta_a(a.y() / ra2, -a.x() / ra2);
    const Vec2 grad_theta_b(b.y() / rb2, -b.x() / rb2);
    grad_alpha = (cross > 0 ? 1.0 : -1.0) * (grad_theta_b - grad_theta_a);
  }
  const double dx = goal_x - point.x();
  // d = |goal_x - x| / d_unit
  const Vec2 grad_d(dx > 0 ? -1 / d_unit : (dx < 0 ? 1 / d_unit : 0), 0);
  const Eigen::Vector2d pair =
      paper_gradient(goal_line_distance(point.x(), goal_x, d_unit), visual_angle(point, posts));
  return pair.x() * grad_d + pair.y() * grad_alpha;
}

double believe(double distance) {
  if (distance == 0) return std::numeric_limits<double>::infinity();
  return 1 / (distance * distance);
}

bool trusted(double believe_value, double trust_threshold) {
  return believe_value >= trust_threshold;
}

}  // namespace model
