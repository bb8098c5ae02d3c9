#include "app/view/what_if_apply.h"

#include "monitor/monitor_commands.h"

namespace fieldlens::view {

ServerApply server_commands(const model::WhatIfLayer& layer, const model::WorldState& edited, bool coach_mode) {
  ServerApply out;
  for (const model::ObjectRef& object : layer.edited_objects()) {
    if (object.is_ball) continue;  // last, after the players
    const model::PlayerRef r = object.player;
    std::string name(1, r.side == model::Side::Left ? 'l' : 'r');  // appended: g++ 12 warns on operator+ here
    name.append(std::to_string(r.unum));
    const model::Player& p = edited.player(r.side, r.unum);
    if (!p.on_pitch()) {
      out.skipped.push_back(name + ": a monitor cannot take a player off the pitch");
      continue;
    }
    if (auto cmd = monitor::format_move_player(r.side, r.unum, p.position.x(), p.position.y(), p.body_deg))
      out.commands.push_back(std::move(*cmd));
    else
      out.skipped.push_back(name + ": not a position the server takes");
  }
  if (layer.ball.position) {
    const model::Vec2 b = edited.ball.position;
    auto cmd = coach_mode ? monitor::format_move_ball(b.x(), b.y()) : monitor::format_drop_ball(b.x(), b.y());
    if (cmd) out.commands.push_back(std::move(*cmd));
    else out.skipped.push_back("ball: not a position the server takes");
  }
  return out;
}

bool coach_mode(const model::ParamSet& server) {
  return server.get("coach", 0) != 0 || server.get("coach_w_referee", 0) != 0;
}

}  // namespace fieldlens::view
