#pragma once
// What-if edits as monitor commands for a live server (Server > Apply what-if, only on
// request): each moved, turned or added player as (dispplayer ..) at its edited place and
// body, the ball as (move (ball) ..) in coach mode or a drop ball (dispfoul ..) otherwise.
// A monitor cannot take a player off the pitch: removals are listed as skipped.
#include <string>
#include <vector>

#include "model/server_params.h"
#include "model/what_if.h"
#include "model/world_state.h"

namespace fieldlens::view {

struct ServerApply {
  std::vector<std::string> commands;  // in order: players (edit order), then the ball
  std::vector<std::string> skipped;   // "r4: a monitor cannot take a player off the pitch"
};

// `edited` is layer.apply(base): the positions and bodies the commands put on the server.
ServerApply server_commands(const model::WhatIfLayer& layer, const model::WorldState& edited, bool coach_mode);

// server::coach or server::coach_w_referee is on in the game's server_param.
bool coach_mode(const model::ParamSet& server);

}  // namespace fieldlens::view
