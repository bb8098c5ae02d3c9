#pragma once
// The compact per-show record of the Timeline (about 950 bytes instead of ~5 KB).
// Encodings round-trip exactly what rcssserver prints:
//  * positions, velocities: int24 in 0.0001 m (the server quantises to 0.0001),
//  * body, neck: int24 in 0.001 deg (quantised to 0.001),
//  * stamina, capacity: a 24-bit decimal (21-bit mantissa, 10^-k, k <= 7): 6 digits,
//  * counters: uint8 offsets from a base kept per group of 256 shows,
//  * slowly changing player attributes (type, view, effort, recovery, focus point,
//    pointing target) and the two teams: uint16 indices into append-only dictionaries.
// Anything that does not fit is kept as a whole WorldState instead (a rare fallback).
#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <type_traits>

#include "model/world_state.h"

namespace monitor::detail {

inline constexpr int kSlots = 2 * model::kMaxPlayersPerSide;
inline constexpr int kCounters = static_cast<int>(model::Counter::Count);

struct PackedPlayer {
  std::uint8_t state[3];
  std::uint8_t pos[6];
  std::uint8_t vel[6];
  std::uint8_t body[3];
  std::uint8_t neck[3];
  std::uint8_t stamina[3];
  std::uint8_t capacity[3];
  std::uint8_t attrs[2];
  std::uint8_t attention;  // 0: none; else unum | 0x80 for the right side
  std::uint8_t counters[kCounters];
};
static_assert(sizeof(PackedPlayer) == 42);

struct PackedShow {
  std::int32_t cycle = 0;
  std::uint16_t sub_step = 0;
  std::uint8_t play_mode = 0;
  std::uint8_t flags = 0;  // kWhole: kept as a WorldState aside
  std::uint16_t teams = 0;
  std::uint16_t counter_base = 0;
  std::uint8_t ball[12];
  PackedPlayer players[kSlots];
  static constexpr std::uint8_t kWhole = 1;
};
static_assert(sizeof(PackedShow) == 948 && std::is_trivially_copyable_v<PackedShow>);  // no padding

// What changes rarely for one player, shared through a dictionary.
struct PlayerAttrs {
  std::int32_t type_id = 0;
  bool view_high = true;
  bool has_point = false;
  double view_width_deg = 90, effort = 1, recovery = 1, focus_dist = 0, focus_dir_deg = 0;
  double point_x = 0, point_y = 0;
  bool operator==(const PlayerAttrs&) const = default;
};
struct PlayerAttrsHash {
  std::size_t operator()(const PlayerAttrs& a) const;
};

using CounterBase = std::array<std::array<std::int32_t, kCounters>, kSlots>;

// 24-bit integer fields.
inline void put24(std::uint8_t* p, std::int32_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
  p[2] = static_cast<std::uint8_t>(v >> 16);
}
inline std::int32_t get24(const std::uint8_t* p) {
  const std::uint32_t u = p[0] | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16);
  return static_cast<std::int32_t>(u << 8) >> 8;  // sign-extend
}
inline std::uint32_t getu24(const std::uint8_t* p) {
  return p[0] | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16);
}

// value == m / scale exactly, |m| < 2^23. False when it is not so. The server prints
// "-0" for tiny negative velocities: -0.0 gets the spare code -2^23 so it prints back.
inline constexpr std::int32_t kNegativeZero = -(1 << 23);
bool encode_fixed(double value, double scale, std::int32_t& m);
inline double decode_fixed(std::int32_t m, double scale) {
  return m == kNegativeZero ? -0.0 : m / scale;
}
// value == m / 10^k, k in 0..7, |m| < 2^20: packed as (m << 3) | k.
bool encode_decimal24(double value, std::int32_t& packed);
double decode_decimal24(std::int32_t packed);

// The show a record holds, its dictionary references looked up in `dicts` (the timeline's
// ShowStore, or the small tables of a chunk read back from the spill file), which has
// attr(i), counter_base(i) and team_pair(i). Not for records flagged kWhole.
template <class Dictionaries>
model::WorldState unpack_show(const PackedShow& r, const Dictionaries& dicts) {
  const CounterBase& base = dicts.counter_base(r.counter_base);
  model::WorldState w;
  w.cycle = r.cycle;
  w.play_mode = static_cast<model::PlayMode>(r.play_mode);
  w.teams = dicts.team_pair(r.teams);
  constexpr double kPos = 1e4, kAng = 1e3;
  w.ball.position = model::Vec2(decode_fixed(get24(r.ball), kPos), decode_fixed(get24(r.ball + 3), kPos));
  w.ball.velocity = model::Vec2(decode_fixed(get24(r.ball + 6), kPos), decode_fixed(get24(r.ball + 9), kPos));
  for (int s = 0; s < kSlots; ++s) {
    const PackedPlayer& q = r.players[s];
    model::Player& p = w.players[s];
    p.state = getu24(q.state);
    p.position = model::Vec2(decode_fixed(get24(q.pos), kPos), decode_fixed(get24(q.pos + 3), kPos));
    p.velocity = model::Vec2(decode_fixed(get24(q.vel), kPos), decode_fixed(get24(q.vel + 3), kPos));
    p.body_deg = decode_fixed(get24(q.body), kAng);
    p.neck_deg = decode_fixed(get24(q.neck), kAng);
    p.stamina = decode_decimal24(get24(q.stamina));
    p.stamina_capacity = decode_decimal24(get24(q.capacity));
    const PlayerAttrs& a = dicts.attr(q.attrs[0] | (q.attrs[1] << 8));
    p.type_id = a.type_id;
    p.view_high = a.view_high;
    p.view_width_deg = a.view_width_deg;
    p.effort = a.effort;
    p.recovery = a.recovery;
    p.focus_dist = a.focus_dist;
    p.focus_dir_deg = a.focus_dir_deg;
    if (a.has_point) p.point_to = model::Vec2(a.point_x, a.point_y);
    if (q.attention != 0)
      p.attention_to = model::PlayerRef{(q.attention & 0x80) ? model::Side::Right : model::Side::Left,
                                        q.attention & 0x7F};
    for (int c = 0; c < kCounters; ++c) p.counters[c] = base[s][c] + q.counters[c];
  }
  return w;
}

}  // namespace monitor::detail
