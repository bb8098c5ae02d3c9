#include "monitor/packed_show_decoder.h"

#include <array>
#include <cstdint>
#include <cstring>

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

// How far one step of the decoder (the header with the ball, or one player) can read from
// where it starts, whatever the text: it takes at most ~45 tokens, each at most 17 bytes
// (7 digits a part), and looks at most 16 bytes ahead: under 800. With more than this left
// in the line a step reads in place; the rest of a line is first copied, zero-padded, so
// the number readers never need a bounds check.
constexpr std::ptrdiff_t kStepReach = 1024;
constexpr std::size_t kPadding = 64;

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

// " ((l 1)" .. " ((r 11)": each player's opening, one compare.
struct PlayerOpenings {
  Pattern slot[kSlots];
  constexpr PlayerOpenings() {
    for (int s = 0; s < kSlots; ++s) {
      const int unum = s % model::kMaxPlayersPerSide + 1;
      char text[8] = {' ', '(', '(', s < model::kMaxPlayersPerSide ? 'l' : 'r', ' ', 0, 0, 0};
      int n = 5;
      if (unum >= 10) text[n++] = static_cast<char>('0' + unum / 10);
      text[n++] = static_cast<char>('0' + unum % 10);
      text[n++] = ')';
      slot[s] = pattern_of(text, n);
    }
  }
};
constexpr PlayerOpenings kOpenings{};

struct Cursor {
  const char* p;
  const char* limit;  // one past the line's last byte
  bool in_tail = false;
  char tail[kStepReach + kPadding];

  explicit Cursor(std::string_view line) : p(line.data()), limit(line.data() + line.size()) {}

  // Before each step: near the end, go on in a zero-padded copy of the rest.
  void make_room() {
    if (in_tail || limit - p >= kStepReach) return;
    const auto n = static_cast<std::size_t>(limit - p);
    if (n > 0) std::memcpy(tail, p, n);
    std::memset(tail + n, 0, kPadding);
    p = tail;
    limit = tail + n;
    in_tail = true;
  }

  [[gnu::always_inline]] bool lit(char c) {
    if (*p != c) return false;
    ++p;
    return true;
  }
  [[gnu::always_inline]] bool lit(const Pattern& want) {
    if ((show_number::load8(p) & want.mask) != want.bytes) return false;
    p += want.length;
    return true;
  }
  template <std::size_t N>
  [[gnu::always_inline]] bool lit(const char (&s)[N]) {
    static_assert(N - 1 <= 8);
    return lit(pattern_of(s, N - 1));
  }
  [[gnu::always_inline]] bool natural(std::uint64_t& v) {
    const int n = show_number::natural(p, v);
    p += n;
    return n > 0;
  }
  [[gnu::always_inline]] bool decimal(Decimal& d) {
    const int n = show_number::decimal(p, d);
    p += n;
    return n > 0;
  }
  [[gnu::always_inline]] bool space_decimal(Decimal& d) {
    if (*p != ' ') return false;
    const int n = show_number::decimal(p + 1, d);
    p += n + 1;
    return n > 0;
  }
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

// 0x + 1..6 hex digits, then ' ' (parse_state_word's value, small enough to pack).
bool state_word(Cursor& c, std::uint8_t* dst) {
  if (!c.lit("0x")) return false;
  std::uint32_t v = 0;
  int n = 0;
  for (; n < 7; ++n, ++c.p) {  // a zero byte (the padding) ends it
    const unsigned ch = static_cast<unsigned char>(*c.p);
    unsigned digit = 0;
    if (ch - '0' < 10u) digit = ch - '0';
    else if ((ch | 0x20u) - 'a' < 6u) digit = (ch | 0x20u) - 'a' + 10;
    else break;
    v = v * 16 + digit;
  }
  if (n == 0 || n == 7 || v > 0xFFFFFFu) return false;
  detail::put24(dst, static_cast<std::int32_t>(v));
  return *c.p == ' ';
}

// One player after "((l 1)" / "((r 1)": everything up to and with its closing ')'.
bool read_player(Cursor& c, detail::PackedPlayer& q, PlayerAttrs& a, std::int32_t* counters) {
  std::uint64_t type = 0;
  if (!c.lit(' ') || !c.natural(type) || type > 1000000) return false;
  a.type_id = static_cast<std::int32_t>(type);
  if (!c.lit(' ') || !state_word(c, q.state)) return false;
  Decimal d;
  if (!c.space_decimal(d) || !fixed(d, 4, q.pos) || !c.space_decimal(d) || !fixed(d, 4, q.pos + 3) ||
      !c.space_decimal(d) || !fixed(d, 4, q.vel) || !c.space_decimal(d) || !fixed(d, 4, q.vel + 3) ||
      !c.space_decimal(d) || !fixed(d, 3, q.body) || !c.space_decimal(d) || !fixed(d, 3, q.neck))
    return false;
  if (!c.lit(" (")) {  // the pointing target
    Decimal x, y;
    if (!c.space_decimal(x) || !c.space_decimal(y) || !c.lit(" (")) return false;
    a.has_point = true;
    a.point_x = to_double(x);
    a.point_y = to_double(y);
  }
  // (v h 90)
  if (!c.lit("v ")) return false;
  if (c.lit('h')) a.view_high = true;
  else if (c.lit('l')) a.view_high = false;
  else return false;
  if (!c.space_decimal(d) || !c.lit(") (")) return false;
  a.view_width_deg = to_double(d);
  // [(fp d dir)]
  if (c.lit("fp")) {
    Decimal dist, dir;
    if (!c.space_decimal(dist) || !c.space_decimal(dir) || !c.lit(") (")) return false;
    a.focus_dist = to_double(dist);
    a.focus_dir_deg = to_double(dir);
  }
  // (s stamina effort recovery [capacity])
  Decimal effort, recovery;
  if (!c.lit('s') || !c.space_decimal(d) || !decimal24(d, q.stamina) || !c.space_decimal(effort) ||
      !c.space_decimal(recovery))
    return false;
  a.effort = to_double(effort);
  a.recovery = to_double(recovery);
  if (c.lit(' ')) {
    if (!c.decimal(d) || !decimal24(d, q.capacity)) return false;
  } else {
    detail::put24(q.capacity, static_cast<std::int32_t>(static_cast<std::uint32_t>(-1) << 3));
  }
  if (!c.lit(") (")) return false;
  // [(f side unum)]
  q.attention = 0;
  if (c.lit("f ")) {
    const bool right = c.lit('r');
    if (!right && !c.lit('l')) return false;
    std::uint64_t unum = 0;
    if (!c.lit(' ') || !c.natural(unum) || unum < 1 || unum > model::kMaxPlayersPerSide || !c.lit(") ("))
      return false;
    q.attention = static_cast<std::uint8_t>(unum | (right ? 0x80 : 0));
  }
  // (c k d t ...): 11 or 12 counters
  if (!c.lit('c')) return false;
  int k = 0;
  while (c.lit(' ')) {
    std::uint64_t v = 0;
    if (k == kCounters || !c.natural(v)) return false;
    counters[k++] = static_cast<std::int32_t>(v);
  }
  if (k < 11) return false;
  for (; k < kCounters; ++k) counters[k] = 0;
  return c.lit("))");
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
  Cursor c(line);
  c.make_room();
  std::uint64_t cycle = 0;
  if (!c.lit("(show ") || !c.natural(cycle)) return false;
  out.cycle = static_cast<std::int32_t>(cycle);
  Decimal d;
  if (!c.lit(" ((b)") || !c.space_decimal(d) || !fixed(d, 4, out.ball) || !c.space_decimal(d) ||
      !fixed(d, 4, out.ball + 3) || !c.space_decimal(d) || !fixed(d, 4, out.ball + 6) ||
      !c.space_decimal(d) || !fixed(d, 4, out.ball + 9) || !c.lit(')'))
    return false;
  PlayerAttrs attrs[kSlots];
  FlatCounters counters;
  for (int s = 0; s < kSlots; ++s) {
    c.make_room();
    if (!c.lit(kOpenings.slot[s]) || !read_player(c, out.players[s], attrs[s], counters.data() + s * kCounters))
      return false;
  }
  if (!c.lit(')')) return false;
  while (c.p < c.limit && (*c.p == ' ' || *c.p == '\t' || *c.p == '\r' || *c.p == '\n' || *c.p == '\0')) ++c.p;
  if (c.p != c.limit) return false;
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
