#pragma once
// librcsc's debug levels (rcsc/common/logger.h): LEVEL_nn is bit nn-1; a line shows when
// (its level & the selected mask) != 0. Names as librcsc spells them.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace agentlog {

using LevelMask = std::uint32_t;
inline constexpr LevelMask kAllLevels = 0xffffffffu;

// "TEAM" for 65536, "LEVEL_22" for an unnamed bit; one name per bit.
std::string level_bit_name(int bit);
// The names of every bit set, joined by '|' ("ACTION|TEAM"; "ANY" for 0xffffffff).
std::string level_names(LevelMask mask);
// "PASS,TEAM", "pass|kick", "all", "none", a decimal or 0x mask; nothing for an unknown name.
std::optional<LevelMask> parse_levels(std::string_view text);

}  // namespace agentlog
