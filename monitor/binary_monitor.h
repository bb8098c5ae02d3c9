#pragma once
// rcssserver's binary monitor protocols (rcss-protocol.md §3.1) into the timeline:
//  * v1 `dispinfo_t`, 2052 bytes: show (positions in 1/16 m, body in whole degrees), msg, draw;
//  * v2 `dispinfo_t2`, 2056 bytes: show (values x 65536, angles in radians x 65536), msg,
//    server params, player params, player types.
// Raw big-endian structs as the server lays them out on x86-64 (padding included). Every
// byte is untrusted: each read is bounds-checked and done with memcpy + ntoh, so a cut or
// odd-sized datagram gives an error naming the offset, never UB.
// The struct pieces are also what the binary v3 game log holds (binary_log_reader.h).
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "model/player_type.h"
#include "model/server_params.h"
#include "model/team.h"
#include "model/world_state.h"
#include "monitor/message_decoder.h"
#include "monitor/show_decoder.h"
#include "monitor/timeline.h"

namespace monitor {

// DispInfoMode (rcssserver src/types.h).
enum class DispMode : int {
  NoInfo = 0, Show = 1, Msg = 2, Draw = 3, Blank = 4, PlayMode = 5, Team = 6,
  PlayerType = 7, ServerParams = 8, PlayerParams = 9,
};

inline constexpr std::size_t kDispInfoV1Bytes = 2052;  // sizeof(dispinfo_t)
inline constexpr std::size_t kDispInfoV2Bytes = 2056;  // sizeof(dispinfo_t2)
// Sizes of the union members (what a reader may rely on; the rest is undefined).
inline constexpr std::size_t kShowInfoV1Bytes = 316;       // showinfo_t, time at 314
inline constexpr std::size_t kShowInfoV2Bytes = 1468;      // showinfo_t2, time at 1464
inline constexpr std::size_t kShortShowInfoV2Bytes = 1428;  // short_showinfo_t2 (v3 log)
inline constexpr std::size_t kTeamPairBytes = 36;          // team_t[2]
inline constexpr std::size_t kServerParamsBytes = 396;     // server_params_t
inline constexpr std::size_t kPlayerParamsBytes = 132;     // player_params_t
inline constexpr std::size_t kPlayerTypeBytes = 88;        // player_type_t
inline constexpr double kShowInfoScale1 = 16.0;            // SHOWINFO_SCALE
inline constexpr double kShowInfoScale2 = 65536.0;         // SHOWINFO_SCALE2

// A datagram that cannot be text: text ones start with '(' (or are empty), binary ones
// with the high byte of the mode short, 0.
bool looks_binary(std::string_view datagram);
// 1 or 2 from the datagram's size (the server always sends the whole struct); nullopt
// for any other size.
std::optional<int> binary_version_of(std::string_view datagram);

// One binary datagram of protocol `version` (1 or 2) applied to `timeline`, as
// apply_datagram does for text: Show, Params, PlayerType, Message, Ignored (draw, blank)
// or Error (with the byte offset), in which case the timeline is unchanged.
DecodeOutcome apply_binary_datagram(std::string_view datagram, int version, Timeline& timeline);
// The same, with the version taken from the size (binary_version_of).
DecodeOutcome apply_binary_datagram(std::string_view datagram, Timeline& timeline);
// The mode short of a binary datagram (nullopt: not binary, or not a DispInfoMode).
std::optional<DispMode> binary_mode_of(std::string_view datagram);
// The text of a whole binary msg datagram (MSG_MODE), up to its NUL; nullopt otherwise.
std::optional<std::string_view> binary_msg_text(std::string_view datagram);

// The big-endian int16 at byte `at` of `bytes` (the caller checks at + 2 <= size), read with
// memcpy so a misaligned offset is fine.
std::int16_t big_endian_i16(std::string_view bytes, std::size_t at);

// ---- struct pieces; `bytes` starts at the struct, offsets in errors are relative to it ----
// showinfo_t (v1): play mode, teams, ball, 22 players, time.
std::optional<DecodeError> decode_showinfo_v1(std::string_view bytes, model::WorldState& out);
// showinfo_t2 (v2): play mode, teams, then a short_showinfo_t2 at byte 40.
std::optional<DecodeError> decode_showinfo_v2(std::string_view bytes, model::WorldState& out);
// short_showinfo_t2: ball, 22 players, time; play mode and teams are left as they are.
std::optional<DecodeError> decode_short_showinfo_v2(std::string_view bytes, model::WorldState& out);
// team_t[2]: names (NUL-padded, 16 bytes at most) and scores.
std::optional<DecodeError> decode_team_pair(std::string_view bytes, std::array<model::Team, 2>& out);
// The parameter structs, under the names the text protocol uses for the same values
// (fields the text form does not have, and unused or spare ones, are left out).
std::optional<DecodeError> decode_server_params(std::string_view bytes, model::ParamSet& out);
std::optional<DecodeError> decode_player_params(std::string_view bytes, model::ParamSet& out);
// player_type_t: `out` gets "id" and the 14 fields of the text player_type.
std::optional<DecodeError> decode_player_type(std::string_view bytes, model::ParamSet& out);

}  // namespace monitor
