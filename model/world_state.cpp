#include "model/world_state.h"

namespace model {

std::array<Player, 2 * kMaxPlayersPerSide> WorldState::empty_slots() {
  std::array<Player, 2 * kMaxPlayersPerSide> slots;
  for (Side s : {Side::Left, Side::Right}) {
    for (int unum = 1; unum <= kMaxPlayersPerSide; ++unum) {
      Player& p = slots[slot_index(s, unum)];
      p.side = s;
      p.unum = unum;
      p.position = Vec2(s == Side::Left ? -3.0 * unum : 3.0 * unum, -37.0);
    }
  }
  return slots;
}

}  // namespace model
