#pragma once
// The measuring tool's numbers (soccerwindow2's ruler): between two field points, the
// distance, the direction, how a ball kicked at full speed travels there and how many cycles
// a player of a given type needs to run there, from the server's motion rules.
#include <optional>

#include "model/player_type.h"
#include "model/server_params.h"
#include "model/vec2.h"

namespace model {

// The server parameters the measurements read (rcssserver's defaults when absent).
struct MotionParams {
  double ball_speed_max = 3.0;  // server::ball_speed_max, m/cycle
  double ball_decay = 0.94;     // server::ball_decay
  double max_power = 100.0;     // server::maxpower, the strongest dash
  bool operator==(const MotionParams&) const = default;
};
MotionParams motion_params_from(const ParamSet& server);

// Direction from `from` to `to` in degrees, as the server measures angles: atan2(dy, dx) in
// the field frame (y down), in (-180, 180]; 0 for the same point.
double direction_deg(const Vec2& from, const Vec2& to);

// The first cycle after which a ball kicked at `first_speed` has rolled `distance` metres
// (each cycle it moves by its speed, then the speed is multiplied by `decay`); nullopt when it
// stops short (distance >= first_speed / (1 - decay)) or for a non-positive speed.
std::optional<int> ball_cycles_to_travel(double distance, double first_speed, double decay);

// The first speed with which a ball comes to rest `distance` metres away:
// distance * (1 - decay), the geometric series' first term.
double ball_first_speed_to_stop(double distance, double decay);

// Cycles a player of `type` needs to run `distance` metres from standing, dashing at full
// power straight ahead every cycle: accel = max_power * dash_power_rate * effort_max, the
// speed capped at player_speed_max, then multiplied by player_decay. nullopt when he cannot
// move (no acceleration) or needs more than `max_cycles`.
std::optional<int> player_cycles_to_run(double distance, const PlayerType& type, const MotionParams& params,
                                        int max_cycles = 1000);

}  // namespace model
