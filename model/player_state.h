#pragma once
// The state bits of a player in a show (enum PlayerState, rcssserver src/types.h).
#include <cstdint>

namespace model::player_state {

inline constexpr uint32_t kStand = 0x1;  // enabled: on the pitch
inline constexpr uint32_t kKick = 0x2;
inline constexpr uint32_t kKickFault = 0x4;
inline constexpr uint32_t kGoalie = 0x8;
inline constexpr uint32_t kCatch = 0x10;
inline constexpr uint32_t kCatchFault = 0x20;
inline constexpr uint32_t kBallToPlayer = 0x40;
inline constexpr uint32_t kPlayerToBall = 0x80;
inline constexpr uint32_t kDiscard = 0x100;
inline constexpr uint32_t kLost = 0x200;
inline constexpr uint32_t kBallCollide = 0x400;
inline constexpr uint32_t kPlayerCollide = 0x800;
inline constexpr uint32_t kTackle = 0x1000;
inline constexpr uint32_t kTackleFault = 0x2000;
inline constexpr uint32_t kBackPass = 0x4000;
inline constexpr uint32_t kFreeKickFault = 0x8000;
inline constexpr uint32_t kPostCollide = 0x10000;
inline constexpr uint32_t kFoulCharged = 0x20000;
inline constexpr uint32_t kYellowCard = 0x40000;
inline constexpr uint32_t kRedCard = 0x80000;
inline constexpr uint32_t kIllegalDefense = 0x100000;

}  // namespace model::player_state
