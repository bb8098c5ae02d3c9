#include "monitor/fast_show.h"

#include <array>
#include <cstdint>

#include "monitor/sexpr.h"

namespace monitor {
namespace {

constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                             1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                             1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// ' ', '\t', '\n', '\r', '\0': what separates atoms.
constexpr auto kBlank = [] {
  std::array<bool, 256> t{};
  for (unsigned char c : {' ', '\t', '\n', '\r', '\0'}) t[c] = true;
  return t;
}();

// Scans the body of a show whose last non-blank byte, at `end`, is its closing ')'.
// That ')' is a sentinel: it is no blank, digit or atom byte, so every scanning loop stops
// on it without a bounds check, and lit(')') never consumes it (only p < end may be
// consumed), so the scan never passes it.
struct Scanner {
  const char* p;
  const char* end;

  void ws() {
    p += *p == ' ';  // the server's separator: one space
    if (kBlank[static_cast<unsigned char>(*p)]) [[unlikely]] {
      while (kBlank[static_cast<unsigned char>(*p)]) ++p;
    }
  }
  bool lit(char c) {
    ws();
    if (*p == c && p < end) {
      ++p;
      return true;
    }
    return false;
  }
  // A one-letter tag such as the `s` of `(s ...)`: the letter, then a space.
  bool tag(char c) { return lit(c) && (*p == ' ' || *p == '\t'); }
  bool peek(char c) {
    ws();
    return *p == c;
  }
  // An atom: up to a delimiter.
  bool word(std::string_view& w) {
    ws();
    const char* s = p;
    while (*p != ' ' && *p != '(' && *p != ')' && *p != '"' && *p != '\t' && *p != '\n' && *p != '\r' &&
           *p != '\0')
      ++p;
    if (p == s) return false;
    w = std::string_view(s, static_cast<std::size_t>(p - s));
    return true;
  }
  bool integer(int& v) {
    ws();
    bool neg = false;
    if (*p == '-') {
      neg = true;
      ++p;
    }
    const char* s = p;
    long long x = 0;
    while (static_cast<unsigned>(*p - '0') < 10 && p - s < 10) x = x * 10 + (*p++ - '0');
    if (p == s || static_cast<unsigned>(*p - '0') < 10) return false;
    if (*p != ' ' && *p != ')' && *p != '(') return false;
    if (x > 2147483647LL + (neg ? 1 : 0)) return false;
    v = static_cast<int>(neg ? -x : x);
    return true;
  }
  // A counter of (c ...): nearly always a plain non-negative integer, read as one; any
  // other form goes through number() and is truncated as before.
  bool counter(int& v) {
    const char* q = p;
    while (*q == ' ') ++q;
    const char* const s = q;
    unsigned x = 0;
    while (static_cast<unsigned>(*q - '0') < 10 && q - s < 9) x = x * 10 + static_cast<unsigned>(*q++ - '0');
    if (q != s && (*q == ' ' || *q == ')' || *q == '(')) {
      p = q;
      v = static_cast<int>(x);
      return true;
    }
    double d = 0;
    if (!number(d)) return false;
    v = sexpr::saturating_int(d);
    return true;
  }
  // The same arithmetic as sexpr::parse_double's fast path (exact for <= 15 digits and
  // |exp10| <= 22); anything longer goes to that function.
  bool number(double& v) {
    const char* q = p;
    while (*q == ' ') ++q;
    const char* const s = q;
    const bool neg = *q == '-';
    q += neg;
    std::uint64_t m = 0;
    const char* const d0 = q;
    while (static_cast<unsigned>(*q - '0') < 10) m = m * 10 + static_cast<unsigned>(*q++ - '0');
    int ndigits = static_cast<int>(q - d0);
    int exp10 = 0;
    if (*q == '.') {
      const char* const f0 = ++q;
      while (static_cast<unsigned>(*q - '0') < 10) m = m * 10 + static_cast<unsigned>(*q++ - '0');
      exp10 = -static_cast<int>(q - f0);
      ndigits -= exp10;
    }
    if (ndigits == 0) return false;
    if (*q == 'e' || *q == 'E') {
      ++q;
      bool eneg = false;
      if (*q == '-' || *q == '+') eneg = *q++ == '-';
      const char* const e0 = q;
      int x = 0;
      while (static_cast<unsigned>(*q - '0') < 10 && q - e0 < 4) x = x * 10 + (*q++ - '0');
      if (q == e0) return false;
      exp10 += eneg ? -x : x;
    }
    if (*q != ' ' && *q != ')' && *q != '(') return false;
    p = q;
    if (ndigits <= 15 && exp10 >= -22 && exp10 <= 22) {
      double x = static_cast<double>(m);
      x = exp10 < 0 ? x / kPow10[-exp10] : x * kPow10[exp10];
      v = neg ? -x : x;
      return true;
    }
    const auto slow = sexpr::parse_double(std::string_view(s, static_cast<std::size_t>(q - s)));
    if (!slow) return false;
    v = *slow;
    return true;
  }
};

bool side_of(char c, model::Side& s) {
  if (c == 'l') s = model::Side::Left;
  else if (c == 'r') s = model::Side::Right;
  else return false;
  return true;
}

bool read_team(Scanner& sc, model::Team& team) {
  std::string_view name;
  if (!sc.word(name)) return false;
  if (name == "null") name = {};
  if (team.name != name) team.name.assign(name.data(), name.size());
  return true;
}

// Sets every field of `pl` but side and unum (the slot's), so the caller need not reset it.
bool read_player(Scanner& sc, model::Player& pl) {
  pl.point_to.reset();
  pl.focus_dist = pl.focus_dir_deg = 0;
  pl.attention_to.reset();
  std::string_view state;
  if (!sc.integer(pl.type_id) || !sc.word(state)) return false;
  const auto word = sexpr::parse_state_word(state);
  if (!word) return false;
  pl.state = *word;
  double n[8];
  int count = 0;
  while (count < 8 && !sc.peek('(')) {
    if (!sc.number(n[count])) return false;
    ++count;
  }
  if (count != 6 && count != 8) return false;
  pl.position = model::Vec2(n[0], n[1]);
  pl.velocity = model::Vec2(n[2], n[3]);
  pl.body_deg = n[4];
  pl.neck_deg = n[5];
  if (count == 8) pl.point_to = model::Vec2(n[6], n[7]);
  // (v h 90)
  std::string_view q;
  if (!sc.lit('(') || !sc.tag('v') || !sc.word(q) || (q != "h" && q != "l")) return false;
  pl.view_high = q == "h";
  if (!sc.number(pl.view_width_deg) || !sc.lit(')')) return false;
  if (!sc.lit('(')) return false;
  // [(fp d dir)]
  if (sc.peek('f') && sc.p + 2 < sc.end && sc.p[1] == 'p' && sc.p[2] == ' ') {
    sc.p += 2;
    if (!sc.number(pl.focus_dist) || !sc.number(pl.focus_dir_deg) || !sc.lit(')') || !sc.lit('('))
      return false;
  }
  // (s st ef rec [cap])
  if (!sc.tag('s') || !sc.number(pl.stamina) || !sc.number(pl.effort) || !sc.number(pl.recovery))
    return false;
  pl.stamina_capacity = -1;
  if (!sc.peek(')') && !sc.number(pl.stamina_capacity)) return false;
  if (!sc.lit(')') || !sc.lit('(')) return false;
  // [(f side unum)]
  if (sc.peek('f')) {
    if (!sc.tag('f')) return false;
    std::string_view side;
    int unum = 0;
    model::Side s;
    if (!sc.word(side) || side.size() != 1 || !side_of(side[0], s) || !sc.integer(unum) ||
        unum < 1 || unum > model::kMaxPlayersPerSide || !sc.lit(')') || !sc.lit('('))
      return false;
    pl.attention_to = model::PlayerRef{s, unum};
  }
  // (c k ... 11 or 12)
  if (!sc.tag('c')) return false;
  int k = 0;
  while (!sc.peek(')')) {
    if (k == static_cast<int>(model::Counter::Count) || !sc.counter(pl.counters[k])) return false;
    ++k;
  }
  if (k < 11) return false;
  for (; k < static_cast<int>(model::Counter::Count); ++k) pl.counters[k] = 0;
  return sc.lit(')') && sc.lit(')');
}

}  // namespace

bool fast_decode_show(std::string_view text, model::WorldState& out, model::PlayMode play_mode,
                      const std::array<model::Team, 2>& teams, bool& had_play_mode, bool& had_teams) {
  static const model::WorldState kEmpty{};
  had_play_mode = had_teams = false;
  while (!text.empty() && kBlank[static_cast<unsigned char>(text.back())]) text.remove_suffix(1);
  if (text.empty() || text.back() != ')') return false;
  Scanner sc{text.data(), text.data() + text.size() - 1};
  if (!sc.lit('(')) return false;
  std::string_view head;
  if (!sc.word(head) || head != "show") return false;
  // Assign piecewise: the team names usually equal the context's, so no allocation; the
  // players read are set whole by read_player, the others reset at the end.
  out.ball = kEmpty.ball;
  out.play_mode = play_mode;
  out.teams[0].score = teams[0].score;
  out.teams[1].score = teams[1].score;
  out.teams[0].penalties = teams[0].penalties;
  out.teams[1].penalties = teams[1].penalties;
  if (out.teams[0].name != teams[0].name) out.teams[0].name = teams[0].name;
  if (out.teams[1].name != teams[1].name) out.teams[1].name = teams[1].name;
  if (!sc.integer(out.cycle)) return false;
  bool seen[2 * model::kMaxPlayersPerSide] = {};
  while (sc.lit('(')) {
    if (sc.lit('(')) {
      std::string_view name;
      if (!sc.word(name) || name.size() != 1) return false;
      if (name[0] == 'b') {
        double b[4];
        if (!sc.lit(')') || !sc.number(b[0]) || !sc.number(b[1]) || !sc.number(b[2]) ||
            !sc.number(b[3]) || !sc.lit(')'))
          return false;
        out.ball.position = model::Vec2(b[0], b[1]);
        out.ball.velocity = model::Vec2(b[2], b[3]);
        continue;
      }
      model::Side side;
      int unum = 0;
      if (!side_of(name[0], side) || !sc.integer(unum) || unum < 1 ||
          unum > model::kMaxPlayersPerSide || !sc.lit(')'))
        return false;
      const int slot = model::WorldState::slot_index(side, unum);
      if (seen[slot]) return false;
      seen[slot] = true;
      out.players[slot].side = side;
      out.players[slot].unum = unum;
      if (!read_player(sc, out.players[slot])) return false;
      continue;
    }
    std::string_view tag;
    if (!sc.word(tag)) return false;
    if (tag == "pm") {
      int pm = 0;
      const auto mode = sc.integer(pm) ? model::play_mode_from_id(pm) : std::nullopt;
      if (!mode || !sc.lit(')')) return false;
      out.play_mode = *mode;
      had_play_mode = true;
    } else if (tag == "tm") {
      int n[6];
      int count = 0;
      if (!read_team(sc, out.teams[0]) || !read_team(sc, out.teams[1])) return false;
      while (!sc.peek(')')) {
        if (count == 6 || !sc.integer(n[count])) return false;
        ++count;
      }
      if ((count != 2 && count != 6) || !sc.lit(')')) return false;
      out.teams[0].score = n[0];
      out.teams[1].score = n[1];
      out.teams[0].penalties.reset();
      out.teams[1].penalties.reset();
      if (count == 6) {
        out.teams[0].penalties = model::PenaltyScore{n[2], n[3]};
        out.teams[1].penalties = model::PenaltyScore{n[4], n[5]};
      }
      had_teams = true;
    } else {
      return false;
    }
  }
  sc.ws();
  if (sc.p != sc.end) return false;  // the closing ')', then only blanks
  for (int slot = 0; slot < 2 * model::kMaxPlayersPerSide; ++slot)
    if (!seen[slot]) out.players[slot] = kEmpty.players[slot];
  return true;
}

}  // namespace monitor
