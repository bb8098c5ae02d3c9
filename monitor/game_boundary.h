#pragma once
// Where one live game ends and the next begins, and which shows do not belong in the
// stream at all. rcssserver says nothing when a game starts: a restarted server shows up
// as a fresh handshake (a new dedicated port answers the re-sent dispinit with
// server_param), as a cycle count that starts again, or as other team names. Fed each
// handshake and each show's facts in arrival order, GameBoundary says whether the show
// goes on the current game, starts a new one (and why), or is a network copy or a late
// datagram to drop. Pure: no clock, no socket.
#include <optional>
#include <string>
#include <string_view>

#include "model/play_mode.h"

namespace monitor {

// What a show says about the game it belongs to.
struct ShowFacts {
  int cycle = 0;
  model::PlayMode play_mode = model::PlayMode::BeforeKickOff;
  std::string left_team, right_team;  // empty while no team is connected
};

// The facts of one monitor datagram (text v3..v5 or binary v1/v2, NUL kept or not):
// nullopt for anything but a show, and for one that is cut or runs into another. A text
// show is read by its header, "(show T (pm N) (tm L R", when it has that layout (every
// rcssserver monitor show does) and its parentheses close at its end; other layouts are
// decoded whole, and give nullopt when they do not decode.
std::optional<ShowFacts> show_facts(std::string_view datagram);

// A show this many cycles or fewer behind the newest one is an out-of-order datagram of
// the same game; further back, the cycle count started again: a new game.
inline constexpr int kReorderWindowCycles = 10;

struct GameVerdict {
  enum Kind {
    SameGame,
    NewGame,    // the event starts a new game; `reason` says why
    Duplicate,  // a second copy of the last play_on show (play_on shows one per cycle)
    Late,       // older than the newest show by kReorderWindowCycles or fewer
  } kind = SameGame;
  std::string reason;       // NewGame: "the cycle went back from 97 to 0", ...
  int previous_cycle = -1;  // NewGame: the last cycle of the game before (-1: none)
  bool new_game() const { return kind == NewGame; }
};

class GameBoundary {
 public:
  // The client adopted a new dedicated port: a server answered a dispinit afresh. After
  // shows of this game that is a new game; before any, the same one (the first connect).
  GameVerdict on_handshake();
  // Each show as it arrives. Duplicate and Late shows leave the state unchanged.
  GameVerdict on_show(const ShowFacts& show);
  bool seen_show() const { return seen_show_; }

 private:
  GameVerdict begin_game(std::string reason);
  void adopt(const ShowFacts& show);

  bool seen_show_ = false;  // in the current game
  int newest_cycle_ = 0;
  model::PlayMode newest_mode_ = model::PlayMode::BeforeKickOff;
  std::string left_, right_;  // the names once known
};

}  // namespace monitor
