#include "agentlog/levels.h"

#include <array>
#include <cctype>
#include <charconv>

namespace agentlog {
namespace {

// Bits 1..21 by librcsc's names (ACTION_CHAIN is bit 20, PLAN 21), TRAINING bit 32.
constexpr std::array<std::string_view, 21> kNames = {
    "SYSTEM", "SENSOR", "WORLD",  "ACTION",        "INTERCEPT",   "KICK",  "HOLD",
    "DRIBBLE", "PASS",  "CROSS",  "SHOOT",         "CLEAR",       "BLOCK", "MARK",
    "POSITIONING", "ROLE", "TEAM", "COMMUNICATION", "ANALYZER", "ACTION_CHAIN", "PLAN"};

bool same_name(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(a[i])) != static_cast<unsigned char>(b[i])) return false;
  return true;
}

std::optional<LevelMask> one_level(std::string_view name) {
  if (same_name(name, "ALL") || same_name(name, "ANY")) return kAllLevels;
  if (same_name(name, "NONE")) return 0u;
  if (same_name(name, "TRAINING")) return 0x80000000u;
  if (same_name(name, "ACT_SEQ")) return 1u << 19;
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (same_name(name, kNames[i])) return 1u << i;
  if (name.size() > 6 && same_name(name.substr(0, 6), "LEVEL_")) {
    int n = 0;
    const auto digits = name.substr(6);
    const auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
    if (ec == std::errc() && p == digits.data() + digits.size() && n >= 1 && n <= 32) return 1u << (n - 1);
  }
  return std::nullopt;
}

}  // namespace

std::string level_bit_name(int bit) {
  if (bit >= 0 && bit < static_cast<int>(kNames.size())) return std::string(kNames[static_cast<std::size_t>(bit)]);
  if (bit == 31) return "TRAINING";
  return "LEVEL_" + std::to_string(bit + 1);
}

std::string level_names(LevelMask mask) {
  if (mask == kAllLevels) return "ANY";
  std::string out;
  for (int bit = 0; bit < 32; ++bit) {
    if ((mask & (1u << bit)) == 0) continue;
    if (!out.empty()) out += '|';
    out += level_bit_name(bit);
  }
  return out.empty() ? "0" : out;
}

std::optional<LevelMask> parse_levels(std::string_view text) {
  if (text.empty()) return std::nullopt;
  if (std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '-') {
    const bool hex = text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
    const auto digits = hex ? text.substr(2) : text;
    long long value = 0;
    const auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value, hex ? 16 : 10);
    if (ec != std::errc() || p != digits.data() + digits.size()) return std::nullopt;
    if (value < -2147483648LL || value > 0xffffffffLL) return std::nullopt;
    return static_cast<LevelMask>(static_cast<std::uint64_t>(value) & 0xffffffffu);
  }
  LevelMask mask = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find_first_of(",|+ ", start);
    if (end == std::string_view::npos) end = text.size();
    const auto name = text.substr(start, end - start);
    if (!name.empty()) {
      const auto bits = one_level(name);
      if (!bits) return std::nullopt;
      mask |= *bits;
    }
    start = end + 1;
  }
  return mask;
}

}  // namespace agentlog
