#include "model/offside_line.h"

#include <algorithm>
#include <limits>

namespace model {

double offside_line_x(const WorldState& world, Side attacking) {
  // u: distance along `attacking`'s direction of play (Left attacks +x).
  const double sign = attacking == Side::Left ? 1.0 : -1.0;
  double last = -std::numeric_limits<double>::infinity();
  double second_last = last;
  for (const Player& p : world.players) {
    if (!p.on_pitch() || p.side == attacking) continue;
    const double u = sign * p.position.x();
    if (u > last) {
      second_last = last;
      last = u;
    } else if (u > second_last) {
      second_last = u;
    }
  }
  const double u = std::max({sign * world.ball.position.x(), second_last, 0.0});
  return sign * u;
}

}  // namespace model
