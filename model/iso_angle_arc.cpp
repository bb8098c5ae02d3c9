#include "model/iso_angle_arc.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace model {

namespace {
// +1 when the pitch lies at x < goal_x (the goal at +x), -1 otherwise.
double towards_goal(const FieldGeometry& field, double goal_x) {
  (void)field;
  return goal_x >= 0 ? 1.0 : -1.0;
}
}  // namespace

IsoAngleArc iso_angle_arc(const FieldGeometry& field, double goal_x, double alpha) {
  // 0 and pi are the degenerate circles (a line, the goal mouth): stay just inside.
  alpha = std::clamp(std::isfinite(alpha) ? alpha : 1.0, 1e-6, std::numbers::pi - 1e-6);
  const double half_width = field.goal_width / 2;
  const double dir = towards_goal(field, goal_x);
  IsoAngleArc arc;
  arc.alpha = alpha;
  arc.center = Vec2(goal_x - dir * half_width / std::tan(alpha), 0);
  arc.radius = half_width / std::sin(alpha);
  return arc;
}

std::vector<std::vector<Vec2>> iso_angle_arc_polylines(const IsoAngleArc& arc,
                                                       const FieldGeometry& field, double goal_x,
                                                       int segments) {
  const double dir = towards_goal(field, goal_x);
  const double half_width = field.goal_width / 2;
  // Angles (from the centre) of the posts; the pitch-side arc runs from post 1 away from
  // the goal to post 2.
  const double phi1 = std::atan2(-half_width, goal_x - arc.center.x());
  double phi2 = std::atan2(half_width, goal_x - arc.center.x());
  // Going from phi1 the long way round (through the side facing the pitch).
  double sweep = phi2 - phi1;
  if (dir > 0) {
    if (sweep > 0) sweep -= 2 * std::numbers::pi;
  } else {
    if (sweep < 0) sweep += 2 * std::numbers::pi;
  }
  std::vector<std::vector<Vec2>> lines;
  std::vector<Vec2> current;
  const double half_length = field.pitch_length / 2;
  const double half_pitch_width = field.pitch_width / 2;
  for (int i = 0; i <= segments; ++i) {
    const double phi = phi1 + sweep * i / segments;
    const Vec2 p = arc.center + arc.radius * Vec2(std::cos(phi), std::sin(phi));
    const bool inside = std::abs(p.x()) <= half_length + 1e-9 &&
                        std::abs(p.y()) <= half_pitch_width + 1e-9 &&
                        dir * (goal_x - p.x()) >= -1e-9;
    if (inside) {
      current.push_back(p);
    } else if (!current.empty()) {
      lines.push_back(std::move(current));
      current.clear();
    }
  }
  if (current.size() > 1) lines.push_back(std::move(current));
  return lines;
}

}  // namespace model
