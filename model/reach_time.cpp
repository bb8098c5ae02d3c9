#include "model/reach_time.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/possession.h"

namespace model {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kTiny = 1e-9;  // keeps a zero acceleration or speed from dividing by zero

// How far the body must turn, in degrees, for its line to pass within `reach` of the point `to`
// away (|to| = d > reach): the angle off the body, |atan2(body x to, body . to)|, less the free
// angle asin(reach / d), as one atan2 of the difference's sine and cosine (the shader does the
// same: one inverse trigonometric function, and no asin, whose slope is unbounded near 1).
double turn_needed_deg(double body_deg, const Vec2& to, double d, double reach) {
  const double rad = body_deg / kDegPerRad;
  const Vec2 body{std::cos(rad), std::sin(rad)};
  const double sin_off = std::abs(body.x() * to.y() - body.y() * to.x()), cos_off = body.dot(to);
  const double sin_free = reach, cos_free = std::sqrt(d * d - reach * reach);  // all times d
  const double angle = std::atan2(sin_off * cos_free - cos_off * sin_free, cos_off * cos_free + sin_off * sin_free);
  return std::max(0.0, angle * kDegPerRad);
}

}  // namespace

Runner runner_of(const Player& player, const PlayerType& type, const ReachParams& params) {
  Runner r;
  r.position = player.position;
  r.velocity = player.velocity;
  r.body_deg = player.body_deg;
  r.reach = type.player_size + type.kickable_margin + params.ball_size;
  r.accel = std::max(kTiny, type.dash_power_rate * type.effort_max * params.max_power);
  r.decay = std::clamp(type.player_decay, 0.0, 1.0 - kTiny);
  r.run_speed = std::max(kTiny, std::min(type.player_speed_max, r.accel / (1.0 - r.decay)));
  r.turn_rate = params.max_moment / (1.0 + std::max(0.0, type.inertia_moment) * player.velocity.norm());
  return r;
}

Runner runner_of(const Player& player, const PlayerTypes& types, const ReachParams& params) {
  return runner_of(player, player_type_of(player.type_id, types), params);
}

ReachTime reach_time_parts(const Runner& r, const Vec2& point) {
  const Vec2 to = point - r.position;
  const double d = to.norm();
  if (d <= r.reach) return {};
  const double turn_deg = turn_needed_deg(r.body_deg, to, d, r.reach);
  ReachTime t;
  t.turn = r.turn_rate > kTiny ? turn_deg / r.turn_rate : 0.0;
  // The velocity along the way, decayed over the turn's cycles; never backwards, never above the run speed.
  const double along = std::clamp(r.velocity.dot(to) / d, 0.0, r.run_speed);
  const double u0 = along * std::pow(r.decay, t.turn);
  const double run = d - r.reach;
  const double accel_time = (r.run_speed - u0) / r.accel;
  const double accel_distance = 0.5 * (u0 + r.run_speed) * accel_time;
  if (run <= accel_distance)
    t.run = (std::sqrt(u0 * u0 + 2.0 * r.accel * run) - u0) / r.accel;
  else
    t.run = accel_time + (run - accel_distance) / r.run_speed;
  return t;
}

double reach_time(const Runner& runner, const Vec2& point) { return reach_time_parts(runner, point).total(); }

}  // namespace model
