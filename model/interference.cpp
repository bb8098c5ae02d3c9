#include "model/interference.h"

namespace model {

Interference interference(const Vec2& point, const GoalPosts& posts,
                          std::span<const Vec2> opponents, const ModelParams& params) {
  Interference result;
  for (const Vec2& o : opponents) {
    if (params.xi_triangle_rule && inside_shot_triangle(point, posts, o))
      ++result.in_triangle;
    else if (params.xi_press_rule && within_press_radius(point, o, params.press_radius))
      ++result.pressing;
  }
  return result;
}

}  // namespace model
