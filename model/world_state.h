#pragma once
// The world at one show: what the model's functions and the views read.
#include <array>
#include <span>

#include "model/ball.h"
#include "model/play_mode.h"
#include "model/player.h"
#include "model/team.h"

namespace model {

inline constexpr int kMaxPlayersPerSide = 11;

struct WorldState {
  int cycle = 0;
  PlayMode play_mode = PlayMode::BeforeKickOff;
  std::array<Team, 2> teams;  // [side_index(Side)]
  Ball ball;
  // All 22 slots, left 1..11 then right 1..11; a slot is in play when on_pitch().
  std::array<Player, 2 * kMaxPlayersPerSide> players = empty_slots();

  Team& team(Side s) { return teams[side_index(s)]; }
  const Team& team(Side s) const { return teams[side_index(s)]; }
  Player& player(Side s, int unum) { return players[slot_index(s, unum)]; }
  const Player& player(Side s, int unum) const { return players[slot_index(s, unum)]; }
  std::span<Player, kMaxPlayersPerSide> side_players(Side s) {
    return std::span<Player, kMaxPlayersPerSide>(players.data() + side_index(s) * kMaxPlayersPerSide,
                                                 kMaxPlayersPerSide);
  }
  std::span<const Player, kMaxPlayersPerSide> side_players(Side s) const {
    return std::span<const Player, kMaxPlayersPerSide>(
        players.data() + side_index(s) * kMaxPlayersPerSide, kMaxPlayersPerSide);
  }

  static constexpr int slot_index(Side s, int unum) {
    return side_index(s) * kMaxPlayersPerSide + (unum - 1);
  }
  // Slots as the server parks them before anyone connects: left n at (-3n, -37),
  // right n at (3n, -37).
  static std::array<Player, 2 * kMaxPlayersPerSide> empty_slots();

  bool operator==(const WorldState&) const = default;
};

}  // namespace model
