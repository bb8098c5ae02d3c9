#pragma once
// How soon a player can be at a field point: the reach-time model of docs/pitch-control.md
// (turn, accelerate, run), from his show (position, velocity, body direction) and his
// heterogeneous type. Pure, double precision: the CPU reference the GPU shaders are checked
// against, and what decide's controlled_area is made of.
#include "model/player.h"
#include "model/player_type.h"
#include "model/vec2.h"

namespace model {

// The server parameters the model reads (rcssserver's defaults).
struct ReachParams {
  double max_power = 100;   // server_param maxpower: the dash power of a full dash
  double max_moment = 180;  // server_param maxmoment: the largest turn moment, degrees
  double ball_size = 0.085;
};

// A player as the model sees him: everything reach_time needs, already derived from the type.
struct Runner {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();  // metres per cycle
  double body_deg = 0;
  double reach = 1.085;     // player_size + kickable_margin + ball_size: he is "there" within it
  double accel = 0.6;       // dash_power_rate * effort_max * max_power, m/cycle^2
  double run_speed = 1.0;   // min(player_speed_max, accel / (1 - player_decay)), m/cycle
  double decay = 0.4;       // player_decay
  double turn_rate = 180;   // max_moment / (1 + inertia_moment * |velocity|), degrees per cycle
  bool operator==(const Runner&) const = default;
};

Runner runner_of(const Player& player, const PlayerType& type, const ReachParams& params = {});
// The runner for `player` with his type from `types` (by id; the default type when unknown).
Runner runner_of(const Player& player, const PlayerTypes& types, const ReachParams& params = {});

// The parts of one reach time, in cycles (fractional: the model is continuous).
struct ReachTime {
  double turn = 0;  // turning the body until the body line passes within `reach` of the point
  double run = 0;   // accelerating from the velocity left after the turn, then running
  double total() const { return turn + run; }
};
ReachTime reach_time_parts(const Runner& runner, const Vec2& point);
double reach_time(const Runner& runner, const Vec2& point);

}  // namespace model
