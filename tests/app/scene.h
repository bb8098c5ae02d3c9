#pragma once
// Hand-built worlds for the app tests (no log needed).
#include "model/player_state.h"
#include "model/world_state.h"

namespace fieldlens::testing {

inline model::WorldState attack_scene(int cycle = 100) {
  model::WorldState w;
  w.cycle = cycle;
  w.play_mode = model::PlayMode::PlayOn;
  w.team(model::Side::Left).name = "LeftFC";
  w.team(model::Side::Right).name = "RightFC";
  w.team(model::Side::Right).score = 1;
  const auto place = [&](model::Side side, int unum, double x, double y, double body, bool goalie = false) {
    model::Player& p = w.player(side, unum);
    p.side = side;
    p.unum = unum;
    p.state = model::player_state::kStand | (goalie ? model::player_state::kGoalie : 0u);
    p.position = {x, y};
    p.body_deg = body;
    p.type_id = unum % 3;
  };
  place(model::Side::Left, 1, -50, 0, 0, true);
  for (int u = 2; u <= 11; ++u) place(model::Side::Left, u, -30 + 7.0 * (u - 2), -25 + 5.5 * (u - 2), 10.0 * u);
  place(model::Side::Right, 1, 50.5, 1.0, 180, true);
  for (int u = 2; u <= 11; ++u) place(model::Side::Right, u, 42 - 6.0 * (u - 2), 20 - 4.5 * (u - 2), 180 - 8.0 * u);
  // Left 9 attacks near the right goal; the ball at its feet.
  w.player(model::Side::Left, 9).position = {38, 4};
  w.ball.position = {38.6, 4.2};
  w.ball.velocity = {0.8, -0.1};
  return w;
}

inline model::PlayerTypes three_types() {
  model::PlayerTypes types(3);
  for (int i = 0; i < 3; ++i) {
    types[static_cast<std::size_t>(i)].id = i;
    types[static_cast<std::size_t>(i)].kick_power_rate = 0.027 - 0.002 * i;
  }
  return types;
}

}  // namespace fieldlens::testing
