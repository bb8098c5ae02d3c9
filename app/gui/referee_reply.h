#pragma once
// The pitch menu's referee controls on a live server (drop ball, free kick, cards): the
// command sent through the session, and what the server answered. These commands get no
// (ok ..) reply; the server's answer is its referee's calls in the cycle the command was
// handled (game3: (dispfoul 0 0 1) -> (referee foul_r) (referee free_kick_l)), so those are
// gathered from the live timeline's messages, as the menu bar's reply line.
#include <cstddef>
#include <optional>
#include <string>

#include "app/gui/game_session.h"

namespace fieldlens::gui {

class RefereeWatch {
 public:
  // Sends `command`; returns "sent (dispfoul 0 0 1)" or why nothing was sent.
  std::string send(GameSession& session, const std::string& command);
  // The referee's calls new since the last call, from the cycle the command went out in and
  // the one after: "server: (referee foul_r) (referee free_kick_l)"; empty when none came.
  // Stops watching once a later show arrived.
  std::string take_line(const GameSession& session);
  bool watching() const { return watch_.has_value(); }

 private:
  struct Watch {
    std::size_t next_message = 0;  // the timeline's message number to read from
    int cycle = 0;                 // the newest show's cycle when the command went out
  };
  std::optional<Watch> watch_;
};

}  // namespace fieldlens::gui
