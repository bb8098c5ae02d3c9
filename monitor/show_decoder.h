#pragma once
// Decoders from rcssserver's text forms into the model's values.
#include <optional>
#include <string>
#include <string_view>

#include "model/play_mode.h"
#include "model/player_type.h"
#include "model/server_params.h"
#include "model/team.h"
#include "model/world_state.h"
#include "monitor/timeline.h"

namespace monitor {

struct DecodeError {
  std::size_t offset = 0;  // byte offset in the decoded text
  std::string message;
};

struct ShowDecodeInfo {
  bool had_play_mode = false;  // monitor shows carry (pm N) ...
  bool had_teams = false;      // ... and (tm ...); log shows do not
};

// `(show T [(pm N)] [(tm L R sl sr [pen x4])] ((b) x y vx vy) player...)`, any of the
// v3/v4/v5 player forms in any mix. `out` is reset to an empty world first; its play
// mode and teams are set from `play_mode` / `teams` unless the show has its own.
std::optional<DecodeError> decode_show(std::string_view text, model::WorldState& out,
                                       model::PlayMode play_mode,
                                       const std::array<model::Team, 2>& teams,
                                       ShowDecodeInfo* info = nullptr);

// `(server_param (name value)...)`, `(player_param ...)`, `(player_type (id N) ...)`:
// `head` gets the first atom; numbers and strings go apart.
std::optional<DecodeError> decode_param_list(std::string_view text, std::string_view& head,
                                             model::ParamSet& numbers, StringParams& strings);
// The model's PlayerType from a player_type's fields (missing ones keep defaults).
model::PlayerType player_type_from(const model::ParamSet& fields);

struct DecodedMsg {
  int cycle = 0;
  int board = 1;
  std::string_view text;
};
// `(msg T B "text")`, the text taken unescaped up to the last quote.
std::optional<DecodeError> decode_msg(std::string_view text, DecodedMsg& out);
// `(change_player_type l 3 5)` / `(change_player_type r 1 goalie)` inside a msg text.
std::optional<PlayerTypeChange> parse_change_player_type(std::string_view msg_text, int cycle);

// Log-only lines.
std::optional<DecodeError> decode_playmode_line(std::string_view text, int& cycle,
                                                model::PlayMode& mode);
std::optional<DecodeError> decode_team_line(std::string_view text, int& cycle,
                                            model::Team& left, model::Team& right);

}  // namespace monitor
