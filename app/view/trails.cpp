#include "app/view/trails.h"

#include <algorithm>

namespace fieldlens::view {

Trails trails(const ShowSource& source, std::size_t current, int cycles, const std::optional<model::PlayerRef>& selected) {
  Trails out;
  const std::size_t size = source.size();
  if (size == 0 || cycles <= 0) return out;
  current = std::min(current, size - 1);
  const int newest = source.cycle(current);
  std::size_t first = current;
  while (first > 0 && current - (first - 1) < kMaxTrailShows && newest - source.cycle(first - 1) <= cycles) --first;
  for (std::size_t i = first; i <= current; ++i) {
    const model::WorldState w = source.world(i);
    out.ball.push_back(w.ball.position);
    if (selected && w.player(selected->side, selected->unum).on_pitch())
      out.player.push_back(w.player(selected->side, selected->unum).position);
  }
  return out;
}

}  // namespace fieldlens::view
