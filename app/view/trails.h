#pragma once
// The trails overlay's points: where the ball and the selected player were over the last N
// cycles up to the current show, oldest first (read from the source, never kept in the view).
#include <cstddef>
#include <optional>
#include <vector>

#include "app/view/show_source.h"
#include "model/player.h"

namespace fieldlens::view {

struct Trails {
  std::vector<model::Vec2> ball;    // oldest first, the current show's last
  std::vector<model::Vec2> player;  // the selected player's, shows where he is on the pitch
  bool operator==(const Trails&) const = default;
};

// Shows back from `current` whose cycle is within `cycles` of its cycle (stoppages repeat a
// cycle: those shows count once each), at most kMaxTrailShows of them.
inline constexpr std::size_t kMaxTrailShows = 1200;
Trails trails(const ShowSource& source, std::size_t current, int cycles, const std::optional<model::PlayerRef>& selected);

}  // namespace fieldlens::view
