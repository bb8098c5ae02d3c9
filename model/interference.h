#pragma once
// xi of Model 1: how many opponents interfere with a shot from a point (model-spec "xi").
#include <span>

#include "model/field_geometry.h"
#include "model/model_params.h"
#include "model/vec2.h"

namespace model {

// Strictly inside the triangle (point, post 1, post 2): the three edge cross products
// have one strict sign. A degenerate triangle (point on the goal line) contains nothing.
inline bool inside_shot_triangle(const Vec2& point, const GoalPosts& posts, const Vec2& o) {
  const auto cross = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  };
  const double c1 = cross(point, posts.first, o);
  const double c2 = cross(posts.first, posts.second, o);
  const double c3 = cross(posts.second, point, o);
  return (c1 > 0 && c2 > 0 && c3 > 0) || (c1 < 0 && c2 < 0 && c3 < 0);
}

// Strictly closer than `radius` to the point.
inline bool within_press_radius(const Vec2& point, const Vec2& o, double radius) {
  return (o - point).squaredNorm() < radius * radius;
}

struct Interference {
  int in_triangle = 0;  // opponents inside (point, post, post)
  int pressing = 0;     // other opponents within press_radius
  int xi() const { return in_triangle + pressing; }
  bool operator==(const Interference&) const = default;
};

// The default xi rule of model-spec; each rule can be switched off in `params`. An
// opponent counts once: in the triangle, else pressing.
Interference interference(const Vec2& point, const GoalPosts& posts,
                          std::span<const Vec2> opponents, const ModelParams& params);

}  // namespace model
