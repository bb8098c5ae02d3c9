#include "monitor/compact_show.h"

#include <bit>
#include <cmath>

namespace monitor::detail {
namespace {
constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7};
constexpr std::int32_t kMax24 = (1 << 23) - 1;
constexpr std::int32_t kMax21 = (1 << 20) - 1;

std::uint64_t bits_of(double v) { return v == 0 ? 0 : std::bit_cast<std::uint64_t>(v); }
}  // namespace

std::size_t PlayerAttrsHash::operator()(const PlayerAttrs& a) const {
  std::uint64_t h = static_cast<std::uint64_t>(a.type_id) * 0x9E3779B97F4A7C15ull;
  h ^= (a.view_high ? 1u : 0u) | (a.has_point ? 2u : 0u);
  for (double v : {a.view_width_deg, a.effort, a.recovery, a.focus_dist, a.focus_dir_deg,
                   a.point_x, a.point_y}) {
    h = (h ^ bits_of(v)) * 0x100000001B3ull;
    h ^= h >> 29;
  }
  return static_cast<std::size_t>(h);
}

bool encode_fixed(double value, double scale, std::int32_t& m) {
  const double scaled = value * scale;
  if (!(scaled > -kMax24 - 0.5 && scaled < kMax24 + 0.5)) return false;  // also NaN
  m = static_cast<std::int32_t>(scaled + (scaled >= 0 ? 0.5 : -0.5));
  if (m == 0 && std::signbit(value)) m = kNegativeZero;
  return m == kNegativeZero ? value == 0 : m / scale == value;
}

bool encode_decimal24(double value, std::int32_t& packed) {
  if (!(std::fabs(value) <= kMax21)) return false;
  for (int k = 0; k <= 7; ++k) {
    const double scaled = value * kPow10[k];
    if (!(std::fabs(scaled) <= kMax21)) return false;
    const auto m = static_cast<std::int32_t>(scaled + (scaled >= 0 ? 0.5 : -0.5));
    if (m / kPow10[k] == value) {
      packed = static_cast<std::int32_t>(static_cast<std::uint32_t>(m) << 3) | k;
      return true;
    }
  }
  return false;
}

double decode_decimal24(std::int32_t packed) {
  const int k = packed & 7;
  const std::int32_t m = packed >> 3;  // arithmetic shift keeps the sign
  return m / kPow10[k];
}

}  // namespace monitor::detail
