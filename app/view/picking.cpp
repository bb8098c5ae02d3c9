#include "app/view/picking.h"

#include <limits>

namespace fieldlens::view {

std::optional<model::PlayerRef> pick_player(const model::WorldState& world,
                                            const FieldTransform& transform,
                                            const model::Vec2& screen_point, double max_pixels) {
  std::optional<model::PlayerRef> best;
  double best_d = max_pixels;
  for (const model::Player& p : world.players) {
    if (!p.on_pitch()) continue;
    const double d = (transform.to_screen(p.position) - screen_point).norm();
    if (d <= best_d) {
      best_d = d;
      best = p.ref();
    }
  }
  return best;
}

std::optional<model::PlayerRef> nearest_to_ball(const model::WorldState& world,
                                                std::optional<model::Side> side) {
  std::optional<model::PlayerRef> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const model::Player& p : world.players) {
    if (!p.on_pitch() || (side && p.side != *side)) continue;
    const double d = (p.position - world.ball.position).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = p.ref();
    }
  }
  return best;
}

}  // namespace fieldlens::view
