#pragma once
// How many shows a log holds and the cycles of its first and last: all `fieldlens info`
// needs of the shows, so it can count them without decoding their positions.
#include <cstddef>
#include <optional>
#include <string_view>

namespace monitor {

class Timeline;

struct ShowCycles {
  std::size_t count = 0;
  int first_cycle = 0, last_cycle = 0;
  void add(int cycle) {
    if (count++ == 0) first_cycle = cycle;
    last_cycle = cycle;
  }
  bool operator==(const ShowCycles&) const = default;
};

ShowCycles show_cycles(const Timeline& timeline);

// The cycle of a show line in the layout rcssserver writes to a log, "(show N ((b) ... )"
// with its brackets balanced: no (pm ..) or (tm ..) before the ball, so the show changes no
// play mode or team. nullopt for any other line (the loader's general path reads those).
// What is inside the brackets is not checked.
std::optional<int> log_show_cycle(std::string_view line);

}  // namespace monitor
