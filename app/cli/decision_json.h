#pragma once
// The JSON form of a WorldDecisions, shared by `fieldlens decide` and scene files:
//   {"cycle", "play_mode", "possession": "l"|"r"|null, "ball": [x, y],
//    "ball_holder": {"side", "unum", "can_kick", "ball_distance"} | null,
//    "players": [{"side", "unum", "x", "y", "d", "alpha", "xi", "f", "fmax",
//                 "shooting_success", "defensive", "role", "decision", "target",
//                 "pass_to", "candidates" (holder only), "reason"}, ...]}
// d / alpha / xi / f / fmax / shooting_success are for the goal the player's side attacks,
// defensive for its own goal, all with the params' d_unit.
#include <nlohmann/json.hpp>
#include <string>

#include "model/world_decisions.h"

namespace fieldlens::cli {

// "l" or "r", as the JSON and the text write a side.
std::string side_text(model::Side side);

nlohmann::json decisions_to_json(const model::WorldState& world,
                                 const model::WorldDecisions& decisions,
                                 const model::FieldGeometry& field,
                                 const model::PlayerTypes& types,
                                 const model::ModelParams& params);

}  // namespace fieldlens::cli
