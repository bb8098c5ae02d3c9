#include "monitor/shot_reading.h"

namespace monitor {

GameShots read_shots(const Timeline& timeline, const model::ModelParams& params) {
  const GameParams game = timeline.params();
  model::ShotFinder finder(model::shot_context_from(game.server, game.player_types, params));
  const std::size_t n = timeline.size();
  for (std::size_t i = 0; i < n; ++i) finder.add(timeline.world(i), i);
  GameShots out;
  out.kicks = finder.kicks();
  out.shots = finder.finish();
  return out;
}

}  // namespace monitor
