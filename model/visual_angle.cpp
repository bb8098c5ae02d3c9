#include "model/visual_angle.h"

#include <algorithm>
#include <cmath>

namespace model {

double visual_angle(const Vec2& point, const GoalPosts& posts) {
  const Vec2 a = posts.first - point;
  const Vec2 b = posts.second - point;
  const double cross = a.x() * b.y() - a.y() * b.x();
  const double dot = a.dot(b);
  if (cross == 0 && dot == 0) return 0;  // at a post: alpha = 0 by definition
  return std::atan2(std::abs(cross), dot);
}

double visual_angle_arccos(const Vec2& point, const GoalPosts& posts) {
  const Vec2 a = posts.first - point;
  const Vec2 b = posts.second - point;
  const double norms = a.norm() * b.norm();
  if (norms == 0) return 0;
  return std::acos(std::clamp(a.dot(b) / norms, -1.0, 1.0));
}

double goal_line_distance(double x, double goal_x, double d_unit) {
  return std::abs(goal_x - x) / d_unit;
}

}  // namespace model
