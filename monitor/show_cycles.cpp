#include "monitor/show_cycles.h"

#include <algorithm>

#include "monitor/timeline.h"

namespace monitor {

ShowCycles show_cycles(const Timeline& t) {
  ShowCycles c;
  c.count = t.size();
  if (c.count > 0) {
    c.first_cycle = t.key(0).cycle;
    c.last_cycle = t.key(c.count - 1).cycle;
  }
  return c;
}

namespace {

// '(' minus ')'. Counted a byte wide in blocks of 64, which g++ vectorises 64 bytes at a
// step (an int per byte measured ~1.5-2x slower).
long bracket_depth(std::string_view text) {
  constexpr std::size_t kBlock = 64;  // |block depth| <= 64 fits a signed char
  long depth = 0;
  for (std::size_t at = 0; at < text.size(); at += kBlock) {
    const std::size_t end = std::min(text.size(), at + kBlock);
    signed char block = 0;
    for (std::size_t i = at; i < end; ++i) block = static_cast<signed char>(block + (text[i] == '(') - (text[i] == ')'));
    depth += block;
  }
  return depth;
}

}  // namespace

std::optional<int> log_show_cycle(std::string_view line) {
  constexpr std::string_view kShow = "(show ", kBall = " ((b) ";
  constexpr std::size_t kMaxDigits = 9;  // below INT_MAX; longer ones go the general way
  if (!line.starts_with(kShow) || !line.ends_with(')')) return std::nullopt;
  std::size_t at = kShow.size();
  int cycle = 0;
  while (at < line.size() && at - kShow.size() < kMaxDigits && line[at] >= '0' && line[at] <= '9')
    cycle = cycle * 10 + (line[at++] - '0');
  if (at == kShow.size() || line.substr(at, kBall.size()) != kBall) return std::nullopt;
  // Balanced: a line cut short (a log still being written) or a flipped bracket goes the
  // general way, which names the fault.
  return bracket_depth(line) == 0 ? std::optional<int>(cycle) : std::nullopt;
}

}  // namespace monitor
