#include "monitor/packed_show_decoder.h"

#include <array>
#include <cstdint>
#include <cstring>

#include "monitor/show_line_tokens.h"
#include "monitor/show_number_scan.h"

namespace monitor {
namespace {

using detail::PackedShow;
using detail::PlayerAttrs;
using detail::kCounters;
using detail::kSlots;
using show_number::Decimal;

constexpr std::uint64_t kPow10i[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};
constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8};
constexpr std::int64_t kMax24 = (1 << 23) - 1;  // compact_show.cpp's fixed-point range
constexpr std::int64_t kMax21 = (1 << 20) - 1;  // and its 24-bit decimal's mantissa

// An 8-byte pattern: the bytes of `s` and which of them count.
struct Pattern {
  std::uint64_t bytes = 0, mask = 0;
  int length = 0;
};
constexpr Pattern pattern_of(const char* s, int length) {
  Pattern p;
  for (int i = 0; i < length; ++i) {
    p.bytes |= std::uint64_t{static_cast<unsigned char>(s[i])} << (8 * i);
    p.mask |= std::uint64_t{0xFF} << (8 * i);
  }
  p.length = length;
  return p;
}
template <std::size_t N>
constexpr Pattern pattern_of(const char (&s)[N]) {
  static_assert(N - 1 <= 8);
  return pattern_of(s, N - 1);
}

// "1" .. "11": each player's unum as written.
struct UnumTexts {
  Pattern unum[model::kMaxPlayersPerSide + 1];
  constexpr UnumTexts() {
    for (int u = 1; u <= model::kMaxPlayersPerSide; ++u) {
      const char text[2] = {static_cast<char>(u >= 10 ? '0' + u / 10 : '0' + u), static_cast<char>('0' + u % 10)};
      unum[u] = u >= 10 ? pattern_of(text, 2) : pattern_of(text, 1);
    }
  }
};
constexpr UnumTexts kUnums{};

// The tokens of one line, read by index: the token and the separators before it.
struct Walk {
  const ShowLineTokens& tokens;
  const char* text = tokens.text();

  int length(int t) const { return tokens.end(t) - tokens.begin(t); }
  const char* at(int t) const { return text + tokens.begin(t); }
  // The separators between token t - 1 and token t are exactly `want`.
  [[gnu::always_inline]] bool before(int t, const Pattern& want) const {
    const int from = tokens.end(t - 1);
    return tokens.begin(t) - from == want.length && (show_number::load8(text + from) & want.mask) == want.bytes;
  }
  [[gnu::always_inline]] bool space_before(int t) const {
    const int from = tokens.end(t - 1);
    return tokens.begin(t) - from == 1 && text[from] == ' ';
  }
  [[gnu::always_inline]] bool is(int t, const Pattern& want) const {
    return length(t) == want.length && (show_number::load8(at(t)) & want.mask) == want.bytes;
  }
  [[gnu::always_inline]] bool natural(int t, std::uint64_t& v) const {
    return show_number::natural(at(t), length(t), v);
  }
  [[gnu::always_inline]] bool decimal(int t, Decimal& d) const {
    return show_number::decimal(at(t), length(t), d);
  }
  // " number" as token t.
  [[gnu::always_inline]] bool space_decimal(int t, Decimal& d) const { return space_before(t) && decimal(t, d); }
};

// encode_fixed's integer (value * 10^digits), read off the text: same result, since the
// text's value is exactly m / 10^digits and the general path parses it correctly rounded.
[[gnu::always_inline]] inline bool fixed(const Decimal& d, int digits, std::uint8_t* dst) {
  const auto m = static_cast<std::int64_t>(d.mantissa * kPow10i[(digits - d.frac) & 7]);
  if ((d.frac > digits) | (m > kMax24)) return false;
  // -m if negative, and -0 as its own code; selects, not branches (the sign is random).
  const auto neg = static_cast<std::int32_t>(d.neg);
  const std::int32_t v = (static_cast<std::int32_t>(m) ^ -neg) + neg;
  detail::put24(dst, (neg & (m == 0)) ? detail::kNegativeZero : v);
  return true;
}

// encode_decimal24 off the text: the fewest decimals that give the value back.
bool decimal24(Decimal d, std::uint8_t* dst) {
  while (d.frac > 0 && d.mantissa % 10 == 0) {
    d.mantissa /= 10;
    --d.frac;
  }
  if (d.frac > 7 || d.mantissa > static_cast<std::uint64_t>(kMax21)) return false;
  const auto m = static_cast<std::int32_t>(d.mantissa);
  const std::int32_t packed =
      static_cast<std::int32_t>(static_cast<std::uint32_t>(d.neg ? -m : m) << 3) | d.frac;
  detail::put24(dst, packed);
  return true;
}

// What Scanner::number gives for the same text (exact mantissa, one exact division).
double to_double(const Decimal& d) {
  const double x = static_cast<double>(d.mantissa) / kPow10[d.frac];
  return d.neg ? -x : x;
}

// 0x + 1..6 hex digits (parse_state_word's value, small enough to pack).
bool state_word(const Walk& w, int t, std::uint8_t* dst) {
  const int n = w.length(t) - 2;
  const char* p = w.at(t);
  if (n < 1 || n > 6 || p[0] != '0' || p[1] != 'x') return false;
  std::uint32_t v = 0;
  for (int i = 2; i < n + 2; ++i) {
    const unsigned ch = static_cast<unsigned char>(p[i]);
    unsigned digit = 0;
    if (ch - '0' < 10u) digit = ch - '0';
    else if ((ch | 0x20u) - 'a' < 6u) digit = (ch | 0x20u) - 'a' + 10;
    else return false;
    v = v * 16 + digit;
  }
  detail::put24(dst, static_cast<std::int32_t>(v));
  return true;
}

constexpr Pattern kLeft = pattern_of("l"), kRight = pattern_of("r");
constexpr Pattern kFirstOpening = pattern_of(") (("), kOpening = pattern_of(")) (("), kCloseOpen = pattern_of(") (");

// Player slot s from its token t (the side's "l" / "r") to its last counter; t is left at
// the token after it. Past the line's tokens every token reads as empty, so nothing matches.
bool read_player(const Walk& w, int& t, int s, detail::PackedPlayer& q, PlayerAttrs& a, std::int32_t* counters) {
  const bool right = s >= model::kMaxPlayersPerSide;
  std::uint64_t type = 0;
  if (!w.before(t, s == 0 ? kFirstOpening : kOpening) || !w.is(t, right ? kRight : kLeft) || !w.space_before(t + 1) ||
      !w.is(t + 1, kUnums.unum[s % model::kMaxPlayersPerSide + 1]) || !w.before(t + 2, pattern_of(") ")) ||
      !w.natural(t + 2, type) || type > 1000000 || !w.space_before(t + 3) || !state_word(w, t + 3, q.state))
    return false;
  a.type_id = static_cast<std::int32_t>(type);
  Decimal x, y, vx, vy, body, neck;
  if (!w.space_decimal(t + 4, x) || !w.space_decimal(t + 5, y) || !w.space_decimal(t + 6, vx) ||
      !w.space_decimal(t + 7, vy) || !w.space_decimal(t + 8, body) || !w.space_decimal(t + 9, neck) ||
      !fixed(x, 4, q.pos) || !fixed(y, 4, q.pos + 3) || !fixed(vx, 4, q.vel) || !fixed(vy, 4, q.vel + 3) ||
      !fixed(body, 3, q.body) || !fixed(neck, 3, q.neck))
    return false;
  t += 10;
  if (w.space_before(t)) {  // the pointing target
    Decimal px, py;
    if (!w.decimal(t, px) || !w.space_decimal(t + 1, py)) return false;
    a.has_point = true;
    a.point_x = to_double(px);
    a.point_y = to_double(py);
    t += 2;
  }
  // (v h 90)
  Decimal width;
  if (!w.before(t, pattern_of(" (")) || !w.is(t, pattern_of("v")) || !w.space_before(t + 1)) return false;
  if (w.is(t + 1, pattern_of("h"))) a.view_high = true;
  else if (w.is(t + 1, pattern_of("l"))) a.view_high = false;
  else return false;
  if (!w.space_decimal(t + 2, width) || !w.before(t + 3, kCloseOpen)) return false;
  a.view_width_deg = to_double(width);
  t += 3;
  // [(fp d dir)]
  if (w.is(t, pattern_of("fp"))) {
    Decimal dist, dir;
    if (!w.space_decimal(t + 1, dist) || !w.space_decimal(t + 2, dir) || !w.before(t + 3, kCloseOpen)) return false;
    a.focus_dist = to_double(dist);
    a.focus_dir_deg = to_double(dir);
    t += 3;
  }
  // (s stamina effort recovery [capacity])
  Decimal stamina, effort, recovery;
  if (!w.is(t, pattern_of("s")) || !w.space_decimal(t + 1, stamina) || !w.space_decimal(t + 2, effort) ||
      !w.space_decimal(t + 3, recovery) || !decimal24(stamina, q.stamina))
    return false;
  a.effort = to_double(effort);
  a.recovery = to_double(recovery);
  t += 4;
  if (w.space_before(t)) {
    Decimal capacity;
    if (!w.decimal(t, capacity) || !decimal24(capacity, q.capacity)) return false;
    ++t;
  } else {
    detail::put24(q.capacity, static_cast<std::int32_t>(static_cast<std::uint32_t>(-1) << 3));
  }
  if (!w.before(t, kCloseOpen)) return false;
  // [(f side unum)]
  q.attention = 0;
  if (w.is(t, pattern_of("f"))) {
    const bool to_right = w.is(t + 1, kRight);
    std::uint64_t unum = 0;
    if (!w.space_before(t + 1) || (!to_right && !w.is(t + 1, kLeft)) || !w.space_before(t + 2) ||
        !w.natural(t + 2, unum) || unum < 1 || unum > model::kMaxPlayersPerSide || !w.before(t + 3, kCloseOpen))
      return false;
    q.attention = static_cast<std::uint8_t>(unum | (to_right ? 0x80 : 0));
    t += 3;
  }
  // (c k d t ...): 11 or 12 counters
  if (!w.is(t, pattern_of("c"))) return false;
  int k = 0;
  for (; k < kCounters && w.space_before(t + 1 + k); ++k) {
    std::uint64_t v = 0;
    if (!w.natural(t + 1 + k, v)) return false;
    counters[k] = static_cast<std::int32_t>(v);
  }
  if (k < 11) return false;
  t += 1 + k;
  for (; k < kCounters; ++k) counters[k] = 0;
  return true;
}

// Every show's counters, all players' in a row, and their offsets from a base.
constexpr int kAllCounters = kSlots * kCounters;
using FlatCounters = std::array<std::int32_t, kAllCounters>;
static_assert(sizeof(FlatCounters) == sizeof(detail::CounterBase));

// The offsets of `counters` from `base` as bytes; true when each is within 0..255. One pass
// with no early exit, so it vectorises: the counters are 0..9999999 and a base any int32,
// so a difference taken unsigned is at most 255 exactly when it is 0..255.
bool counter_offsets(const FlatCounters& counters, const detail::CounterBase& base_rows,
                     std::uint8_t (&offsets)[kAllCounters]) {
  FlatCounters base;
  std::memcpy(base.data(), &base_rows, sizeof(base));
  std::uint32_t out_of_range = 0;
  for (int i = 0; i < kAllCounters; ++i) {
    const std::uint32_t d = static_cast<std::uint32_t>(counters[i]) - static_cast<std::uint32_t>(base[i]);
    out_of_range |= d > 255u;
    offsets[i] = static_cast<std::uint8_t>(d);
  }
  return out_of_range == 0;
}

}  // namespace

bool decode_log_show_packed(std::string_view line, detail::ShowStore& store, PackedShow& out) {
  while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r' ||
                           line.back() == '\n' || line.back() == '\0'))
    line.remove_suffix(1);
  if (!line.starts_with("(show ")) return false;
  ShowLineTokens tokens;
  if (!tokens.cut(line)) return false;
  const Walk w{tokens};
  // (show N ((b) x y vx vy): tokens 0 .. 6
  std::uint64_t cycle = 0;
  Decimal bx, by, bvx, bvy;
  if (tokens.count() < 7 || tokens.begin(1) != 6 || !w.natural(1, cycle) || !w.before(2, pattern_of(" ((")) ||
      !w.is(2, pattern_of("b")) || !w.before(3, pattern_of(") ")) || !w.decimal(3, bx) ||
      !w.space_decimal(4, by) || !w.space_decimal(5, bvx) || !w.space_decimal(6, bvy) || !fixed(bx, 4, out.ball) ||
      !fixed(by, 4, out.ball + 3) || !fixed(bvx, 4, out.ball + 6) || !fixed(bvy, 4, out.ball + 9))
    return false;
  out.cycle = static_cast<std::int32_t>(cycle);
  PlayerAttrs attrs[kSlots];
  FlatCounters counters;
  int t = 7;
  for (int s = 0; s < kSlots; ++s) {
    // A player takes at most ~45 tokens: within the slack past the last one.
    if (t > tokens.count() || !read_player(w, t, s, out.players[s], attrs[s], counters.data() + s * kCounters)) return false;
  }
  // ... (last counter))) and nothing after it.
  const int tail = tokens.end(t - 1);
  if (t != tokens.count() || tokens.size() - tail != 3 || std::memcmp(tokens.text() + tail, ")))", 3) != 0)
    return false;
  // Only now the dictionaries: a line that does not parse leaves them as they were.
  for (int s = 0; s < kSlots; ++s) {
    std::uint16_t index = 0;
    if (!store.attrs_index_for(s, attrs[s], index)) return false;
    out.players[s].attrs[0] = static_cast<std::uint8_t>(index);
    out.players[s].attrs[1] = static_cast<std::uint8_t>(index >> 8);
  }
  const std::size_t n = store.counter_bases.size();
  std::uint8_t offsets[kAllCounters];
  if (n > 0 && counter_offsets(counters, store.counter_bases[n - 1], offsets)) {
    out.counter_base = static_cast<std::uint16_t>(n - 1);
  } else {
    detail::CounterBase base;
    std::memcpy(&base, counters.data(), sizeof(base));
    if (n >= 65535 || !store.counter_bases.push_back(base)) return false;
    out.counter_base = static_cast<std::uint16_t>(n);
    counter_offsets(counters, store.counter_bases[n], offsets);  // all zero
  }
  for (int s = 0; s < kSlots; ++s) std::memcpy(out.players[s].counters, offsets + s * kCounters, kCounters);
  return true;
}

}  // namespace monitor
