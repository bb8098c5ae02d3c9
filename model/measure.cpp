#include "model/measure.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace model {

MotionParams motion_params_from(const ParamSet& server) {
  const MotionParams defaults;
  return {server.get("ball_speed_max", defaults.ball_speed_max), server.get("ball_decay", defaults.ball_decay),
          server.get("maxpower", defaults.max_power)};
}

double direction_deg(const Vec2& from, const Vec2& to) {
  const Vec2 d = to - from;
  if (d.x() == 0 && d.y() == 0) return 0;
  return std::atan2(d.y(), d.x()) * 180.0 / std::numbers::pi;
}

std::optional<int> ball_cycles_to_travel(double distance, double first_speed, double decay) {
  if (!(first_speed > 0) || !(decay >= 0) || !(decay < 1) || !std::isfinite(distance)) return std::nullopt;
  if (distance <= 0) return 0;
  if (distance >= first_speed / (1 - decay)) return std::nullopt;  // the limit of the series
  double travelled = 0, speed = first_speed;
  for (int cycles = 1; cycles <= 100000; ++cycles) {
    travelled += speed;
    if (travelled >= distance) return cycles;
    speed *= decay;
  }
  return std::nullopt;
}

double ball_first_speed_to_stop(double distance, double decay) { return std::max(0.0, distance) * (1 - decay); }

std::optional<int> player_cycles_to_run(double distance, const PlayerType& type, const MotionParams& params,
                                        int max_cycles) {
  if (!std::isfinite(distance)) return std::nullopt;
  if (distance <= 0) return 0;
  const double accel = params.max_power * type.dash_power_rate * type.effort_max;
  if (!(accel > 0) || !(type.player_speed_max > 0)) return std::nullopt;
  double run = 0, speed = 0;
  for (int cycles = 1; cycles <= max_cycles; ++cycles) {
    speed = std::min(speed + accel, type.player_speed_max);
    run += speed;
    if (run >= distance) return cycles;
    speed *= type.player_decay;
  }
  return std::nullopt;
}

}  // namespace model
