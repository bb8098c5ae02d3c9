#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

namespace model {

// Values match rcssserver's side numbers (dispplayer/dispfoul: 1 left, -1 right).
enum class Side : int8_t { Left = 1, Right = -1 };

constexpr Side opponent(Side s) { return s == Side::Left ? Side::Right : Side::Left; }
constexpr int side_index(Side s) { return s == Side::Left ? 0 : 1; }
constexpr char side_char(Side s) { return s == Side::Left ? 'l' : 'r'; }
constexpr std::optional<Side> side_from_char(char c) {
  if (c == 'l' || c == 'L') return Side::Left;
  if (c == 'r' || c == 'R') return Side::Right;
  return std::nullopt;
}

}  // namespace model
