#include "agentlog/debug_message.h"

#include <charconv>
#include <cmath>
#include <memory>

namespace agentlog {
namespace {

struct Node {
  enum class Kind { Atom, Quoted, List } kind = Kind::Atom;
  std::string_view text;  // atom / quoted contents
  std::vector<Node> items;
};

constexpr int kMaxDepth = 6;
constexpr int kMaxResyncs = 32;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Parses one element at `pos`; false on malformed input (pos is left past what was read).
bool parse_node(std::string_view s, std::size_t& pos, Node& out, int depth) {
  while (pos < s.size() && is_space(s[pos])) ++pos;
  if (pos >= s.size()) return false;
  const char c = s[pos];
  if (c == '"') {
    // Nothing is escaped and comments may hold '"': the string ends at a '"' before ')'.
    std::size_t close = pos + 1;
    for (;;) {
      close = s.find('"', close);
      if (close == std::string_view::npos) return false;
      std::size_t after = close + 1;
      while (after < s.size() && s[after] == ' ') ++after;
      if (after >= s.size() || s[after] == ')') break;
      ++close;
    }
    out.kind = Node::Kind::Quoted;
    out.text = s.substr(pos + 1, close - pos - 1);
    pos = close + 1;
    return true;
  }
  if (c == '(') {
    if (depth >= kMaxDepth) return false;
    out.kind = Node::Kind::List;
    ++pos;
    for (;;) {
      while (pos < s.size() && is_space(s[pos])) ++pos;
      if (pos >= s.size()) return false;
      if (s[pos] == ')') {
        ++pos;
        return true;
      }
      Node child;
      if (!parse_node(s, pos, child, depth + 1)) return false;
      out.items.push_back(std::move(child));
    }
  }
  if (c == ')') return false;
  const std::size_t start = pos;
  while (pos < s.size() && !is_space(s[pos]) && s[pos] != '(' && s[pos] != ')' && s[pos] != '"') ++pos;
  out.kind = Node::Kind::Atom;
  out.text = s.substr(start, pos - start);
  return true;
}

bool number(const Node& n, double& v) {
  if (n.kind != Node::Kind::Atom) return false;
  const auto [p, ec] = std::from_chars(n.text.data(), n.text.data() + n.text.size(), v);
  return ec == std::errc() && p == n.text.data() + n.text.size() && std::isfinite(v);
}

bool integer(const Node& n, int& v) {
  if (n.kind != Node::Kind::Atom) return false;
  const auto [p, ec] = std::from_chars(n.text.data(), n.text.data() + n.text.size(), v);
  return ec == std::errc() && p == n.text.data() + n.text.size();
}

bool is_atom(const Node& n, std::string_view text) { return n.kind == Node::Kind::Atom && n.text == text; }

// `(NAME ...)` children of a token after `from`: the comment `(c "...")`, `(bd B)`, `(pt D)`.
const Node* sub_list(const Node& token, std::size_t from, std::string_view name) {
  for (std::size_t i = from; i < token.items.size(); ++i) {
    const Node& n = token.items[i];
    if (n.kind == Node::Kind::List && !n.items.empty() && is_atom(n.items[0], name)) return &n;
  }
  return nullptr;
}

std::string comment_of(const Node& token, std::size_t from) {
  const Node* c = sub_list(token, from, "c");
  if (c != nullptr && c->items.size() >= 2 && c->items[1].kind == Node::Kind::Quoted)
    return std::string(c->items[1].text);
  return {};
}

std::optional<double> angle_of(const Node& token, std::size_t from, std::string_view name) {
  const Node* n = sub_list(token, from, name);
  double v = 0;
  if (n != nullptr && n->items.size() >= 2 && number(n->items[1], v)) return v;
  return std::nullopt;
}

// Numbers items[1..count]; false when any is missing or not a finite number.
bool numbers(const Node& token, std::size_t count, double* out) {
  if (token.items.size() < count + 1) return false;
  for (std::size_t i = 0; i < count; ++i)
    if (!number(token.items[i + 1], out[i])) return false;
  return true;
}

std::string color_of(const Node& token, std::size_t at) {
  if (at < token.items.size() && token.items[at].kind == Node::Kind::Quoted) return std::string(token.items[at].text);
  return {};
}

bool parse_self(const Node& t, DebugView& view) {
  SelfBelief self;
  if (t.items.size() < 3 || t.items[1].kind != Node::Kind::Atom || t.items[1].text.size() != 1) return false;
  self.side = t.items[1].text[0];
  if (is_atom(t.items[2], "c")) {  // the coach
    view.self = self;
    return true;
  }
  double v[6];
  if (t.items.size() < 10 || !integer(t.items[2], self.unum) || !integer(t.items[3], self.player_type)) return false;
  for (int i = 0; i < 6; ++i)
    if (!number(t.items[static_cast<std::size_t>(4 + i)], v[i])) return false;
  self.pos = {v[0], v[1]};
  self.vel = {v[2], v[3]};
  self.body = v[4];
  self.neck = v[5];
  self.comment = comment_of(t, 10);
  self.counts = parse_counts(self.comment);
  view.self = std::move(self);
  return true;
}

bool parse_ball(const Node& t, DebugView& view) {
  BallBelief ball;
  double v[4];
  if (!numbers(t, 2, v)) return false;
  ball.pos = {v[0], v[1]};
  if (numbers(t, 4, v)) ball.vel = model::Vec2(v[2], v[3]);
  ball.comment = comment_of(t, 3);
  ball.counts = parse_counts(ball.comment);
  view.ball = std::move(ball);
  return true;
}

bool parse_player(const Node& t, BeliefKind kind, DebugView& view) {
  PlayerBelief p;
  p.kind = kind;
  std::size_t at = 1;
  if (kind == BeliefKind::Teammate || kind == BeliefKind::Opponent) {
    if (t.items.size() < 5 || !integer(t.items[1], p.unum) || !integer(t.items[2], p.player_type)) return false;
    at = 3;
  }
  double x = 0, y = 0;
  if (t.items.size() < at + 2 || !number(t.items[at], x) || !number(t.items[at + 1], y)) return false;
  p.pos = {x, y};
  p.body = angle_of(t, at + 2, "bd");
  p.pointing = angle_of(t, at + 2, "pt");
  p.comment = comment_of(t, at + 2);
  p.counts = parse_counts(p.comment);
  auto& list = kind == BeliefKind::Teammate   ? view.teammates
               : kind == BeliefKind::Opponent ? view.opponents
                                              : view.unknown;
  list.push_back(std::move(p));
  return true;
}

bool parse_shape(const Node& t, std::string_view name, DebugView& view) {
  Shape s;
  double v[6];
  if (name == "line") {
    if (!numbers(t, 4, v)) return false;
    s.kind = ShapeKind::Line;
    s.x = v[0]; s.y = v[1]; s.x2 = v[2]; s.y2 = v[3];
    s.color = color_of(t, 5);
  } else if (name == "tri") {
    if (!numbers(t, 6, v)) return false;
    s.kind = ShapeKind::Triangle;
    s.x = v[0]; s.y = v[1]; s.x2 = v[2]; s.y2 = v[3]; s.x3 = v[4]; s.y3 = v[5];
    s.color = color_of(t, 7);
  } else if (name == "rect") {  // corners: left top right bottom
    if (!numbers(t, 4, v)) return false;
    s.kind = ShapeKind::Rect;
    s.x = v[0]; s.y = v[1]; s.w = v[2] - v[0]; s.h = v[3] - v[1];
    s.color = color_of(t, 5);
  } else {
    if (!numbers(t, 3, v)) return false;
    s.kind = ShapeKind::Circle;
    s.x = v[0]; s.y = v[1]; s.r = v[2];
    s.color = color_of(t, 4);
  }
  s.stopped = view.time.stopped;
  view.shapes.push_back(std::move(s));
  return true;
}

bool parse_time(const Node& t, DebugView& view) {
  if (t.items.size() < 2 || t.items[1].kind != Node::Kind::Atom) return false;
  const std::string_view v = t.items[1].text;
  int c = 0, st = 0;
  auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), c);
  if (ec != std::errc() || c < 0) return false;
  if (p != v.data() + v.size()) {
    if (*p != ',') return false;
    auto [p2, ec2] = std::from_chars(p + 1, v.data() + v.size(), st);
    if (ec2 != std::errc() || p2 != v.data() + v.size() || st < 0) return false;
  }
  view.time = {c, st};
  view.has_time = true;
  return true;
}

// One top-level token; false when it is unknown or malformed.
bool apply_token(const Node& t, DebugView& view) {
  if (t.kind != Node::Kind::List || t.items.empty() || t.items[0].kind != Node::Kind::Atom) return false;
  const std::string_view name = t.items[0].text;
  if (name == "debug") {
    const Node* fv = sub_list(t, 1, "format-version");
    return fv != nullptr && fv->items.size() >= 2 && integer(fv->items[1], view.format_version);
  }
  if (name == "time") return parse_time(t, view);
  if (name == "s") return parse_self(t, view);
  if (name == "b") return parse_ball(t, view);
  if (name == "t") return parse_player(t, BeliefKind::Teammate, view);
  if (name == "o") return parse_player(t, BeliefKind::Opponent, view);
  if (name == "ut") return parse_player(t, BeliefKind::UnknownTeammate, view);
  if (name == "uo") return parse_player(t, BeliefKind::UnknownOpponent, view);
  if (name == "u") return parse_player(t, BeliefKind::Unknown, view);
  if (name == "say" || name == "message") {
    if (t.items.size() < 2 || t.items[1].kind != Node::Kind::Quoted) return false;
    if (name == "say") view.say = std::string(t.items[1].text);
    else view.message = std::string(t.items[1].text);
    return true;
  }
  if (name == "hear") {
    for (std::size_t i = 1; i < t.items.size(); ++i) {
      const Node& h = t.items[i];
      Heard heard;
      if (h.kind != Node::Kind::List || h.items.size() < 2 || !integer(h.items[0], heard.sender) ||
          h.items[1].kind != Node::Kind::Quoted)
        return false;
      heard.what = std::string(h.items[1].text);
      view.hear.push_back(std::move(heard));
    }
    return true;
  }
  if (name == "target-teammate") {
    int n = 0;
    if (t.items.size() < 2 || !integer(t.items[1], n)) return false;
    view.target_teammate = n;
    return true;
  }
  if (name == "target-point") {
    double v[2];
    if (!numbers(t, 2, v)) return false;
    view.target_point = model::Vec2(v[0], v[1]);
    return true;
  }
  if (name == "line" || name == "tri" || name == "rect" || name == "circle") return parse_shape(t, name, view);
  return false;
}

void note_problem(DebugView& view, std::size_t at, std::string_view what) {
  ++view.skipped_tokens;
  if (view.first_problem.empty()) view.first_problem = std::string(what) + " at byte " + std::to_string(at);
}

}  // namespace

BeliefCounts parse_counts(std::string_view comment) {
  BeliefCounts counts;
  std::size_t i = 0;
  auto read = [&](int& out) {
    int v = 0;
    const auto [p, ec] = std::from_chars(comment.data() + i, comment.data() + comment.size(), v);
    if (ec != std::errc()) return false;
    out = v;
    i = static_cast<std::size_t>(p - comment.data());
    return true;
  };
  if (i < comment.size() && comment[i] == 'G') {
    counts.goalie = true;
    ++i;
  }
  // Letters as librcsc writes them; anything after the known prefix is free text.
  while (i < comment.size() && comment[i] != '|') {
    const char c = comment[i++];
    bool ok = true;
    switch (c) {
      case 'u': ok = read(counts.unum); break;
      case 'p': ok = read(counts.pos); break;
      case 'v': ok = read(counts.vel); break;
      case 'f': ok = read(counts.face); break;
      case 'g': ok = read(counts.pos); break;
      case 'r': ok = read(counts.rpos); break;
      case ',': ok = read(counts.ball_reach); break;
      case '(': {
        const auto close = comment.find(')', i);
        if (close == std::string_view::npos) return counts;
        i = close + 1;
        break;
      }
      case 't': case 'k': case 'y': break;
      default: return counts;
    }
    if (!ok) return counts;
  }
  return counts;
}

DebugView parse_debug_message(std::string_view text) {
  DebugView view;
  while (!text.empty() && (text.back() == '\0' || is_space(text.back()))) text.remove_suffix(1);
  std::size_t pos = 0;
  while (pos < text.size() && is_space(text[pos])) ++pos;
  if (pos >= text.size() || text[pos] != '(') {
    note_problem(view, pos, "message does not start with '('");
    return view;
  }
  ++pos;
  int resyncs = 0;
  while (pos < text.size()) {
    while (pos < text.size() && is_space(text[pos])) ++pos;
    if (pos >= text.size()) break;
    if (text[pos] == ')') {
      view.closed = true;
      break;
    }
    const std::size_t start = pos;
    Node token;
    // A token that is never closed swallows the rest, the message's own ')' included: then
    // nothing is left after it, and it counts as unbalanced.
    std::size_t after = pos;
    const bool parsed = parse_node(text, after, token, 1);
    std::size_t rest = after;
    while (rest < text.size() && is_space(text[rest])) ++rest;
    if (parsed && rest < text.size()) {
      pos = after;
      if (!apply_token(token, view)) {
        const std::string_view name =
            token.kind == Node::Kind::List && !token.items.empty() ? token.items[0].text : std::string_view("?");
        note_problem(view, start, "unknown or malformed token '" + std::string(name.substr(0, 32)) + "'");
      }
      continue;
    }
    note_problem(view, start, "unbalanced token");
    ++view.unbalanced_tokens;
    // Each resync may scan to the end again: a bounded number keeps a hostile 1 MB message linear.
    if (++resyncs > kMaxResyncs) {
      note_problem(view, start, "too many unbalanced tokens: the rest skipped");
      break;
    }
    // Resync at the next " (" after the bad token's start, as soccerwindow2 skips to the next '('.
    const std::size_t next = text.find(" (", start + 1);
    if (next == std::string_view::npos) break;
    pos = next + 1;
  }
  if (view.format_version != 5) note_problem(view, 0, "format-version is not 5");
  return view;
}

}  // namespace agentlog
