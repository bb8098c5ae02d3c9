#pragma once
// One text message from rcssserver (a monitor datagram or a game-log line) applied to a
// timeline: show -> append_show, server_param / player_param / player_type -> params,
// msg -> add_message (+ set_player_type_of for change_player_type), log-only
// (playmode ..) / (team ..) -> note_play_mode / note_teams, bare (error ..) / (ok ..) /
// (warning ..) / (init ..) -> returned as a reply. Binary v1/v2 datagrams go to
// apply_binary_datagram (binary_monitor.h).
#include <string>
#include <string_view>

#include "monitor/timeline.h"

namespace monitor {

struct DecodeOutcome {
  enum Kind { Show, Params, PlayerType, Message, Reply, PlayMode, Teams, Ignored, Error } kind;
  std::string detail;  // the reply text, or the error (with its byte offset)
};

// `text` may end with NULs / whitespace (datagram terminator, log newline).
DecodeOutcome apply_datagram(std::string_view text, Timeline& timeline);

}  // namespace monitor
