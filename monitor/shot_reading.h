#pragma once
// A loaded game's shots (model/shots.h) with the game's own server parameters and types.
#include <vector>

#include "model/model_params.h"
#include "model/shots.h"
#include "monitor/timeline.h"

namespace monitor {

struct GameShots {
  std::vector<model::Shot> shots;
  std::vector<model::Kick> kicks;
};

// Every show of `timeline` in order through model::ShotFinder.
GameShots read_shots(const Timeline& timeline, const model::ModelParams& params);

}  // namespace monitor
