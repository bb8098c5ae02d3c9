#pragma once
// The librcsc debug-server message (format-version 5): one S-expression a decision, sent over
// UDP to the debug server and written to TEAM-UNUM.dcl. It holds the agent's world model (self,
// ball, players with the counts of cycles since each was seen), its targets, what it said and
// heard, a comment and shapes. Parsed as untrusted text: quote-aware, a bad token is skipped
// and counted, the rest kept. Values stay in the frame written (agent_frame.h converts).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "agentlog/log_line.h"
#include "model/vec2.h"

namespace agentlog {

// Counts from a comment string: cycles since last seen (0 this cycle, 1000 never), -1 absent.
struct BeliefCounts {
  int pos = -1;
  int vel = -1;
  int face = -1;
  int unum = -1;        // players: since the number was seen
  int rpos = -1;        // ball: position relative to self
  int ball_reach = -1;  // players: estimated steps to the ball (1000 = not estimated)
  bool goalie = false;
};
BeliefCounts parse_counts(std::string_view comment);

struct SelfBelief {
  char side = '?';  // 'l' / 'r' as written
  int unum = 0;     // 0: the coach ("(s l c)")
  int player_type = -1;
  model::Vec2 pos = model::Vec2::Zero();
  model::Vec2 vel = model::Vec2::Zero();
  double body = 0;  // absolute, degrees
  double neck = 0;  // relative to the body
  std::string comment;
  BeliefCounts counts;
};

struct BallBelief {
  model::Vec2 pos = model::Vec2::Zero();
  std::optional<model::Vec2> vel;
  std::string comment;
  BeliefCounts counts;
};

enum class BeliefKind { Teammate, Opponent, UnknownTeammate, UnknownOpponent, Unknown };
struct PlayerBelief {
  BeliefKind kind = BeliefKind::Teammate;
  int unum = 0;  // 0 when not known (ut / uo / u)
  int player_type = -1;
  model::Vec2 pos = model::Vec2::Zero();
  std::optional<double> body;      // (bd B)
  std::optional<double> pointing;  // (pt D)
  std::string comment;
  BeliefCounts counts;
};

struct Heard {
  int sender = 0;
  std::string what;
};

struct DebugView {
  LogTime time;
  bool has_time = false;
  int format_version = 0;
  std::optional<SelfBelief> self;
  std::optional<BallBelief> ball;
  std::vector<PlayerBelief> teammates, opponents, unknown;  // unknown: ut, uo and u
  std::optional<model::Vec2> target_point;
  std::optional<int> target_teammate;
  std::optional<std::string> say;
  std::vector<Heard> hear;
  std::string message;  // the "A|B|...|" text
  std::vector<Shape> shapes;  // line, triangle, rect (as left top w h), circle
  std::uint32_t skipped_tokens = 0;  // unknown or malformed, skipped
  std::uint32_t unbalanced_tokens = 0;  // of those, the ones whose parentheses or quotes did not close
  bool closed = false;                  // the message's own list closed: it was not cut short
  std::string first_problem;         // what the first skipped token was, and its byte offset
};

// `text` is the message without the datagram's NUL (a trailing NUL is ignored).
DebugView parse_debug_message(std::string_view text);

}  // namespace agentlog
