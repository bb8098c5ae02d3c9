#include "monitor/show_decoder.h"

#include "monitor/sexpr.h"

namespace monitor {
namespace {

using sexpr::Reader;
using sexpr::Token;
using sexpr::TokenKind;

DecodeError error_at(std::size_t offset, std::string message) {
  return DecodeError{offset, std::move(message)};
}

// A cursor over one message with helpers that turn a wrong token into a DecodeError.
class Cursor {
 public:
  explicit Cursor(std::string_view text) : reader_(sexpr::trim_message(text)) {}

  Token next() { return reader_.next(); }
  Token peek() { return reader_.peek(); }
  Reader& reader() { return reader_; }

  std::optional<DecodeError> fail(const Token& t, std::string_view what) {
    if (t.kind == TokenKind::Error)
      return error_at(reader_.error_offset(), std::string(reader_.error()));
    if (t.kind == TokenKind::End) return error_at(t.offset, "unexpected end, expected " + std::string(what));
    return error_at(t.offset, "expected " + std::string(what) + ", got '" +
                                  std::string(t.text.substr(0, 40)) + "'");
  }
  bool expect(TokenKind kind, std::optional<DecodeError>& err, std::string_view what) {
    const Token t = next();
    if (t.kind == kind) return true;
    err = fail(t, what);
    return false;
  }
  bool atom(std::string_view& out, std::optional<DecodeError>& err, std::string_view what) {
    const Token t = next();
    if (t.kind == TokenKind::Atom) {
      out = t.text;
      return true;
    }
    err = fail(t, what);
    return false;
  }
  bool number(double& out, std::optional<DecodeError>& err, std::string_view what) {
    const Token t = next();
    if (t.kind == TokenKind::Atom) {
      if (const auto v = sexpr::parse_double(t.text)) {
        out = *v;
        return true;
      }
    }
    err = fail(t, what);
    return false;
  }
  bool integer(int& out, std::optional<DecodeError>& err, std::string_view what) {
    const Token t = next();
    if (t.kind == TokenKind::Atom) {
      if (const auto v = sexpr::parse_int(t.text)) {
        out = *v;
        return true;
      }
    }
    err = fail(t, what);
    return false;
  }
  // Reads up to `max` numbers until the list closes; the Close is consumed.
  int numbers_until_close(double* out, int max, std::optional<DecodeError>& err,
                          std::string_view what) {
    int count = 0;
    while (true) {
      const Token t = next();
      if (t.kind == TokenKind::Close) return count;
      if (t.kind != TokenKind::Atom || count == max) {
        err = fail(t, what);
        return -1;
      }
      const auto v = sexpr::parse_double(t.text);
      if (!v) {
        err = fail(t, what);
        return -1;
      }
      out[count++] = *v;
    }
  }

 private:
  Reader reader_;
};

std::string team_name_from(std::string_view atom) {
  return atom == "null" ? std::string() : std::string(atom);
}

// (tm L R sl sr [pl ml pr mr]) or the body of a log (team T L R sl sr [...]): reads from
// the names on, consumes the Close.
std::optional<DecodeError> read_teams(Cursor& c, model::Team& left, model::Team& right) {
  std::optional<DecodeError> err;
  std::string_view l, r;
  if (!c.atom(l, err, "left team name") || !c.atom(r, err, "right team name")) return err;
  double n[6];
  const int count = c.numbers_until_close(n, 6, err, "team scores");
  if (count < 0) return err;
  if (count != 2 && count != 6)
    return error_at(c.reader().offset(), "team needs 2 scores (+4 penalty numbers)");
  left = model::Team{team_name_from(l), static_cast<int>(n[0]), std::nullopt};
  right = model::Team{team_name_from(r), static_cast<int>(n[1]), std::nullopt};
  if (count == 6) {
    left.penalties = model::PenaltyScore{static_cast<int>(n[2]), static_cast<int>(n[3])};
    right.penalties = model::PenaltyScore{static_cast<int>(n[4]), static_cast<int>(n[5])};
  }
  return std::nullopt;
}

// After "((l 3)" has been read: the rest of the player up to and including its Close.
std::optional<DecodeError> read_player(Cursor& c, model::Player& p) {
  std::optional<DecodeError> err;
  int type = 0;
  if (!c.integer(type, err, "player type")) return err;
  p.type_id = type;
  std::string_view state;
  if (!c.atom(state, err, "player state")) return err;
  const auto word = sexpr::parse_state_word(state);
  if (!word) return error_at(c.reader().offset() - state.size(), "bad player state word");
  p.state = *word;
  // x y vx vy body neck [pointX pointY]: with type and state, 8 or 10 numbers.
  double n[8];
  int count = 0;
  while (c.peek().kind == TokenKind::Atom) {
    if (count == 8) return error_at(c.peek().offset, "too many player numbers");
    if (!c.number(n[count], err, "player number")) return err;
    ++count;
  }
  if (c.peek().kind != TokenKind::Open) return c.fail(c.peek(), "'(v' after the player numbers");
  if (count != 6 && count != 8)
    return error_at(c.peek().offset, "a player needs 8 or 10 numbers before (v");
  p.position = model::Vec2(n[0], n[1]);
  p.velocity = model::Vec2(n[2], n[3]);
  p.body_deg = n[4];
  p.neck_deg = n[5];
  if (count == 8) p.point_to = model::Vec2(n[6], n[7]);
  while (true) {
    const Token t = c.next();
    if (t.kind == TokenKind::Close) return std::nullopt;
    if (t.kind != TokenKind::Open) return c.fail(t, "'(' or ')' in player");
    std::string_view tag;
    if (!c.atom(tag, err, "player part tag")) return err;
    if (tag == "v") {
      std::string_view q;
      if (!c.atom(q, err, "view quality")) return err;
      p.view_high = q != "l";
      double w[1];
      if (c.numbers_until_close(w, 1, err, "view width") != 1)
        return err ? err : error_at(t.offset, "view needs a width");
      p.view_width_deg = w[0];
    } else if (tag == "fp") {
      double f[2];
      if (c.numbers_until_close(f, 2, err, "focus point") != 2)
        return err ? err : error_at(t.offset, "fp needs 2 numbers");
      p.focus_dist = f[0];
      p.focus_dir_deg = f[1];
    } else if (tag == "s") {
      double s[4];
      const int k = c.numbers_until_close(s, 4, err, "stamina numbers");
      if (k < 0) return err;
      if (k < 3) return error_at(t.offset, "s needs 3 or 4 numbers");
      p.stamina = s[0];
      p.effort = s[1];
      p.recovery = s[2];
      p.stamina_capacity = k == 4 ? s[3] : -1;
    } else if (tag == "f") {
      std::string_view side;
      int unum = 0;
      if (!c.atom(side, err, "focus side") || !c.integer(unum, err, "focus unum")) return err;
      const auto s = side.size() == 1 ? model::side_from_char(side[0]) : std::nullopt;
      if (!s || unum < 1 || unum > model::kMaxPlayersPerSide)
        return error_at(t.offset, "bad attention target");
      p.attention_to = model::PlayerRef{*s, unum};
      if (!c.expect(TokenKind::Close, err, "')' after attention target")) return err;
    } else if (tag == "c") {
      double k[static_cast<int>(model::Counter::Count)];
      const int m = c.numbers_until_close(k, static_cast<int>(model::Counter::Count), err,
                                          "counters");
      if (m < 0) return err;
      if (m < 11) return error_at(t.offset, "c needs 11 or 12 counters");
      for (int i = 0; i < m; ++i) p.counters[i] = sexpr::saturating_int(k[i]);
    } else {
      if (!c.reader().skip_list()) return error_at(t.offset, "unterminated player part");
    }
  }
}

}  // namespace

std::optional<DecodeError> decode_show(std::string_view text, model::WorldState& out,
                                       model::PlayMode play_mode,
                                       const std::array<model::Team, 2>& teams,
                                       ShowDecodeInfo* info) {
  static const model::WorldState kEmpty{};
  out = kEmpty;
  out.play_mode = play_mode;
  out.teams = teams;
  if (info) *info = {};
  Cursor c(text);
  std::optional<DecodeError> err;
  std::string_view head;
  if (!c.expect(TokenKind::Open, err, "'(show'") || !c.atom(head, err, "'show'")) return err;
  if (head != "show") return error_at(0, "not a show");
  if (!c.integer(out.cycle, err, "show time")) return err;
  bool seen[2 * model::kMaxPlayersPerSide] = {};
  while (true) {
    const Token t = c.next();
    if (t.kind == TokenKind::Close) break;
    if (t.kind != TokenKind::Open) return c.fail(t, "'(' in show");
    const Token inner = c.next();
    if (inner.kind == TokenKind::Atom) {
      if (inner.text == "pm") {
        int pm = 0;
        if (!c.integer(pm, err, "play mode id")) return err;
        const auto mode = model::play_mode_from_id(pm);
        if (!mode) return error_at(inner.offset, "play mode id out of range");
        out.play_mode = *mode;
        if (info) info->had_play_mode = true;
        if (!c.expect(TokenKind::Close, err, "')' after pm")) return err;
      } else if (inner.text == "tm") {
        if (auto e = read_teams(c, out.teams[0], out.teams[1])) return e;
        if (info) info->had_teams = true;
      } else {
        if (!c.reader().skip_list()) return error_at(inner.offset, "unterminated show part");
      }
      continue;
    }
    if (inner.kind != TokenKind::Open) return c.fail(inner, "object name in show");
    std::string_view name;
    if (!c.atom(name, err, "object name")) return err;
    if (name == "b") {
      if (!c.expect(TokenKind::Close, err, "')' after b")) return err;
      double b[4];
      const int k = c.numbers_until_close(b, 4, err, "ball numbers");
      if (k < 0) return err;
      if (k != 4) return error_at(inner.offset, "ball needs 4 numbers");
      out.ball.position = model::Vec2(b[0], b[1]);
      out.ball.velocity = model::Vec2(b[2], b[3]);
      continue;
    }
    const auto side = name.size() == 1 ? model::side_from_char(name[0]) : std::nullopt;
    int unum = 0;
    if (!side) return error_at(inner.offset, "unknown object in show");
    if (!c.integer(unum, err, "unum")) return err;
    if (unum < 1 || unum > model::kMaxPlayersPerSide) return error_at(inner.offset, "unum out of range");
    if (!c.expect(TokenKind::Close, err, "')' after unum")) return err;
    const int slot = model::WorldState::slot_index(*side, unum);
    if (seen[slot]) return error_at(inner.offset, "player listed twice");
    seen[slot] = true;
    model::Player& p = out.players[slot];
    if (auto e = read_player(c, p)) return e;
  }
  const Token end = c.next();
  if (end.kind != TokenKind::End) return c.fail(end, "end of show");
  return std::nullopt;
}

std::optional<DecodeError> decode_param_list(std::string_view text, std::string_view& head,
                                             model::ParamSet& numbers, StringParams& strings) {
  Cursor c(text);
  std::optional<DecodeError> err;
  if (!c.expect(TokenKind::Open, err, "'('") || !c.atom(head, err, "message name")) return err;
  while (true) {
    const Token t = c.next();
    if (t.kind == TokenKind::Close) break;
    if (t.kind != TokenKind::Open) return c.fail(t, "'(name value)'");
    std::string_view name;
    if (!c.atom(name, err, "parameter name")) return err;
    const Token v = c.next();
    if (v.kind == TokenKind::String) {
      strings[std::string(name)] = std::string(v.text);
    } else if (v.kind == TokenKind::Atom) {
      const auto d = sexpr::parse_double(v.text);
      if (d) {
        numbers.values[std::string(name)] = *d;
      } else {
        strings[std::string(name)] = std::string(v.text);  // e.g. a bare word
      }
    } else {
      return c.fail(v, "parameter value");
    }
    if (!c.expect(TokenKind::Close, err, "')' after parameter")) return err;
  }
  const Token end = c.next();
  if (end.kind != TokenKind::End) return c.fail(end, "end of message");
  return std::nullopt;
}

model::PlayerType player_type_from(const model::ParamSet& f) {
  model::PlayerType t;
  t.id = static_cast<int>(f.get("id", 0));
  t.player_speed_max = f.get("player_speed_max", t.player_speed_max);
  t.stamina_inc_max = f.get("stamina_inc_max", t.stamina_inc_max);
  t.player_decay = f.get("player_decay", t.player_decay);
  t.inertia_moment = f.get("inertia_moment", t.inertia_moment);
  t.dash_power_rate = f.get("dash_power_rate", t.dash_power_rate);
  t.player_size = f.get("player_size", t.player_size);
  t.kickable_margin = f.get("kickable_margin", t.kickable_margin);
  t.kick_rand = f.get("kick_rand", t.kick_rand);
  t.extra_stamina = f.get("extra_stamina", t.extra_stamina);
  t.effort_max = f.get("effort_max", t.effort_max);
  t.effort_min = f.get("effort_min", t.effort_min);
  t.kick_power_rate = f.get("kick_power_rate", t.kick_power_rate);
  t.foul_detect_probability = f.get("foul_detect_probability", t.foul_detect_probability);
  t.catchable_area_l_stretch = f.get("catchable_area_l_stretch", t.catchable_area_l_stretch);
  return t;
}

std::optional<DecodeError> decode_msg(std::string_view text, DecodedMsg& out) {
  Cursor c(text);
  std::optional<DecodeError> err;
  std::string_view head;
  if (!c.expect(TokenKind::Open, err, "'(msg'") || !c.atom(head, err, "'msg'")) return err;
  if (head != "msg") return error_at(0, "not a msg");
  if (!c.integer(out.cycle, err, "msg time") || !c.integer(out.board, err, "msg board")) return err;
  const std::size_t at = c.reader().offset();
  const auto body = c.reader().rest_as_unescaped_text();
  if (!body) return error_at(at, "msg text must be quoted");
  out.text = *body;
  return std::nullopt;
}

std::optional<PlayerTypeChange> parse_change_player_type(std::string_view msg_text, int cycle) {
  Reader r(msg_text);
  if (r.next().kind != TokenKind::Open) return std::nullopt;
  const Token head = r.next();
  if (head.kind != TokenKind::Atom || head.text != "change_player_type") return std::nullopt;
  const Token side = r.next();
  const Token unum = r.next();
  const Token type = r.next();
  if (side.kind != TokenKind::Atom || unum.kind != TokenKind::Atom || type.kind != TokenKind::Atom)
    return std::nullopt;
  if (r.next().kind != TokenKind::Close) return std::nullopt;
  const auto s = side.text.size() == 1 ? model::side_from_char(side.text[0]) : std::nullopt;
  const auto u = sexpr::parse_int(unum.text);
  if (!s || !u || *u < 1 || *u > model::kMaxPlayersPerSide) return std::nullopt;
  PlayerTypeChange change;
  change.cycle = cycle;
  change.side = *s;
  change.unum = *u;
  if (type.text == "goalie") {
    change.goalie = true;
  } else {
    const auto id = sexpr::parse_int(type.text);
    if (!id || *id < 0) return std::nullopt;
    change.type_id = *id;
  }
  return change;
}

std::optional<DecodeError> decode_playmode_line(std::string_view text, int& cycle,
                                                model::PlayMode& mode) {
  Cursor c(text);
  std::optional<DecodeError> err;
  std::string_view head, name;
  if (!c.expect(TokenKind::Open, err, "'(playmode'") || !c.atom(head, err, "'playmode'")) return err;
  if (head != "playmode") return error_at(0, "not a playmode line");
  if (!c.integer(cycle, err, "playmode time")) return err;
  const std::size_t at = c.reader().offset();
  if (!c.atom(name, err, "play mode name")) return err;
  const auto m = model::play_mode_from_name(name);
  if (!m) {
    const auto id = sexpr::parse_int(name);  // tolerate a number
    const auto by_id = id ? model::play_mode_from_id(*id) : std::nullopt;
    if (!by_id) return error_at(at, "unknown play mode '" + std::string(name.substr(0, 40)) + "'");
    mode = *by_id;
  } else {
    mode = *m;
  }
  if (!c.expect(TokenKind::Close, err, "')' after play mode")) return err;
  const Token end = c.next();
  if (end.kind != TokenKind::End) return c.fail(end, "end of playmode line");
  return std::nullopt;
}

std::optional<DecodeError> decode_team_line(std::string_view text, int& cycle,
                                            model::Team& left, model::Team& right) {
  Cursor c(text);
  std::optional<DecodeError> err;
  std::string_view head;
  if (!c.expect(TokenKind::Open, err, "'(team'") || !c.atom(head, err, "'team'")) return err;
  if (head != "team") return error_at(0, "not a team line");
  if (!c.integer(cycle, err, "team time")) return err;
  if (auto e = read_teams(c, left, right)) return e;
  const Token end = c.next();
  if (end.kind != TokenKind::End) return c.fail(end, "end of team line");
  return std::nullopt;
}

}  // namespace monitor
