#include "monitor/binary_monitor.h"

#include <arpa/inet.h>

#include <cstdint>
#include <cstring>
#include <numbers>

#include "monitor/show_decoder.h"

namespace monitor {

std::int16_t big_endian_i16(std::string_view bytes, std::size_t at) {
  std::uint16_t v = 0;
  std::memcpy(&v, bytes.data() + at, sizeof v);
  return static_cast<std::int16_t>(ntohs(v));
}

namespace {

// Big-endian reads at checked offsets. Callers check the size once per struct (need()).
struct BigEndian {
  std::string_view bytes;
  std::int16_t i16(std::size_t at) const { return big_endian_i16(bytes, at); }
  std::uint16_t u16(std::size_t at) const { return static_cast<std::uint16_t>(i16(at)); }
  std::int32_t i32(std::size_t at) const {
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, sizeof v);
    return static_cast<std::int32_t>(ntohl(v));
  }
  double scaled(std::size_t at) const { return i32(at) / kShowInfoScale2; }
};

std::optional<DecodeError> need(std::string_view bytes, std::size_t size, std::string_view what) {
  if (bytes.size() >= size) return std::nullopt;
  return DecodeError{bytes.size(), std::string(what) + " needs " + std::to_string(size) +
                                       " bytes, the datagram has " + std::to_string(bytes.size()) +
                                       " (cut at byte " + std::to_string(bytes.size()) + ")"};
}

DecodeError at(std::size_t offset, std::string message) { return DecodeError{offset, std::move(message)}; }

double degrees_from_scaled_radians(std::int32_t v) {
  return v / kShowInfoScale2 * (180.0 / std::numbers::pi);
}

std::optional<DecodeError> play_mode_at(std::string_view bytes, std::size_t offset, model::PlayMode& out) {
  const int id = static_cast<unsigned char>(bytes[offset]);
  const auto mode = model::play_mode_from_id(id);
  if (!mode) return at(offset, "play mode " + std::to_string(id) + " is not one rcssserver has");
  out = *mode;
  return std::nullopt;
}

// `time` is sent as a short; read it unsigned so cycles up to 65535 survive.
int cycle_at(const BigEndian& be, std::size_t offset) { return be.u16(offset); }

// ---- parameter tables: the struct's fields in order, under their text names ----
enum class Field { Scaled32, Raw16, Raw32 };
struct ParamField {
  const char* name;
  std::size_t offset;
  Field kind;
};

// server_params_t (396 bytes). Left out: control_radius_width, kickable_area and lcm_step
// (derived; the text form has no such parameters), the seven NEW_QSTEP quantize steps
// (always -1), slowness_on_top_for_right_team (the server fills it from the left team's
// value). Floats are truncated (not rounded) to 1/65536 by the server.
constexpr ParamField kServerParams[] = {
    {"goal_width", 0, Field::Scaled32}, {"inertia_moment", 4, Field::Scaled32},
    {"player_size", 8, Field::Scaled32}, {"player_decay", 12, Field::Scaled32},
    {"player_rand", 16, Field::Scaled32}, {"player_weight", 20, Field::Scaled32},
    {"player_speed_max", 24, Field::Scaled32}, {"player_accel_max", 28, Field::Scaled32},
    {"stamina_max", 32, Field::Scaled32}, {"stamina_inc_max", 36, Field::Scaled32},
    {"recover_init", 40, Field::Scaled32}, {"recover_dec_thr", 44, Field::Scaled32},
    {"recover_min", 48, Field::Scaled32}, {"recover_dec", 52, Field::Scaled32},
    {"effort_init", 56, Field::Scaled32}, {"effort_dec_thr", 60, Field::Scaled32},
    {"effort_min", 64, Field::Scaled32}, {"effort_dec", 68, Field::Scaled32},
    {"effort_inc_thr", 72, Field::Scaled32}, {"effort_inc", 76, Field::Scaled32},
    {"kick_rand", 80, Field::Scaled32}, {"team_actuator_noise", 84, Field::Raw16},
    {"prand_factor_l", 88, Field::Scaled32}, {"prand_factor_r", 92, Field::Scaled32},
    {"kick_rand_factor_l", 96, Field::Scaled32}, {"kick_rand_factor_r", 100, Field::Scaled32},
    {"ball_size", 104, Field::Scaled32}, {"ball_decay", 108, Field::Scaled32},
    {"ball_rand", 112, Field::Scaled32}, {"ball_weight", 116, Field::Scaled32},
    {"ball_speed_max", 120, Field::Scaled32}, {"ball_accel_max", 124, Field::Scaled32},
    {"dash_power_rate", 128, Field::Scaled32}, {"kick_power_rate", 132, Field::Scaled32},
    {"kickable_margin", 136, Field::Scaled32}, {"control_radius", 140, Field::Scaled32},
    // 144: control_radius_width
    {"maxpower", 148, Field::Scaled32}, {"minpower", 152, Field::Scaled32},
    {"maxmoment", 156, Field::Scaled32}, {"minmoment", 160, Field::Scaled32},
    {"maxneckmoment", 164, Field::Scaled32}, {"minneckmoment", 168, Field::Scaled32},
    {"maxneckang", 172, Field::Scaled32}, {"minneckang", 176, Field::Scaled32},
    {"visible_angle", 180, Field::Scaled32}, {"visible_distance", 184, Field::Scaled32},
    {"wind_dir", 188, Field::Scaled32}, {"wind_force", 192, Field::Scaled32},
    {"wind_ang", 196, Field::Scaled32}, {"wind_rand", 200, Field::Scaled32},
    // 204: kickable_area
    {"catchable_area_l", 208, Field::Scaled32}, {"catchable_area_w", 212, Field::Scaled32},
    {"catch_probability", 216, Field::Scaled32}, {"goalie_max_moves", 220, Field::Raw16},
    {"ckick_margin", 224, Field::Scaled32}, {"offside_active_area_size", 228, Field::Scaled32},
    {"wind_none", 232, Field::Raw16}, {"wind_random", 234, Field::Raw16},
    {"say_coach_cnt_max", 236, Field::Raw16}, {"say_coach_msg_size", 238, Field::Raw16},
    {"clang_win_size", 240, Field::Raw16}, {"clang_define_win", 242, Field::Raw16},
    {"clang_meta_win", 244, Field::Raw16}, {"clang_advice_win", 246, Field::Raw16},
    {"clang_info_win", 248, Field::Raw16}, {"clang_mess_delay", 250, Field::Raw16},
    {"clang_mess_per_cycle", 252, Field::Raw16}, {"half_time", 254, Field::Raw16},
    {"simulator_step", 256, Field::Raw16}, {"send_step", 258, Field::Raw16},
    {"recv_step", 260, Field::Raw16}, {"sense_body_step", 262, Field::Raw16},
    // 264: lcm_step
    {"say_msg_size", 266, Field::Raw16}, {"hear_max", 268, Field::Raw16},
    {"hear_inc", 270, Field::Raw16}, {"hear_decay", 272, Field::Raw16},
    {"catch_ban_cycle", 274, Field::Raw16}, {"slow_down_factor", 276, Field::Raw16},
    {"use_offside", 278, Field::Raw16}, {"forbid_kick_off_offside", 280, Field::Raw16},
    {"offside_kick_margin", 284, Field::Scaled32}, {"audio_cut_dist", 288, Field::Scaled32},
    {"quantize_step", 292, Field::Scaled32}, {"quantize_step_l", 296, Field::Scaled32},
    // 300..327: the NEW_QSTEP steps
    {"coach", 328, Field::Raw16}, {"coach_w_referee", 330, Field::Raw16},
    {"old_coach_hear", 332, Field::Raw16}, {"send_vi_step", 334, Field::Raw16},
    {"slowness_on_top_for_left_team", 336, Field::Scaled32},
    // 340: slowness_on_top_for_right_team
    {"keepaway_length", 344, Field::Scaled32}, {"keepaway_width", 348, Field::Scaled32},
    {"ball_stuck_area", 352, Field::Scaled32}, {"max_tackle_power", 356, Field::Scaled32},
    {"max_back_tackle_power", 360, Field::Scaled32}, {"tackle_dist", 364, Field::Scaled32},
    {"tackle_back_dist", 368, Field::Scaled32}, {"tackle_width", 372, Field::Scaled32},
    {"start_goal_l", 376, Field::Raw16}, {"start_goal_r", 378, Field::Raw16},
    {"fullstate_l", 380, Field::Raw16}, {"fullstate_r", 382, Field::Raw16},
    {"drop_ball_time", 384, Field::Raw16}, {"synch_mode", 386, Field::Raw16},
    {"synch_offset", 388, Field::Raw16}, {"synch_micro_sleep", 390, Field::Raw16},
    {"point_to_ban", 392, Field::Raw16}, {"point_to_duration", 394, Field::Raw16},
};

// player_params_t (132 bytes); the tail (a spare long, nine spare shorts) is left out.
constexpr ParamField kPlayerParams[] = {
    {"player_types", 0, Field::Raw16}, {"subs_max", 2, Field::Raw16}, {"pt_max", 4, Field::Raw16},
    {"player_speed_max_delta_min", 8, Field::Scaled32},
    {"player_speed_max_delta_max", 12, Field::Scaled32},
    {"stamina_inc_max_delta_factor", 16, Field::Scaled32},
    {"player_decay_delta_min", 20, Field::Scaled32}, {"player_decay_delta_max", 24, Field::Scaled32},
    {"inertia_moment_delta_factor", 28, Field::Scaled32},
    {"dash_power_rate_delta_min", 32, Field::Scaled32},
    {"dash_power_rate_delta_max", 36, Field::Scaled32},
    {"player_size_delta_factor", 40, Field::Scaled32},
    {"kickable_margin_delta_min", 44, Field::Scaled32},
    {"kickable_margin_delta_max", 48, Field::Scaled32},
    {"kick_rand_delta_factor", 52, Field::Scaled32},
    {"extra_stamina_delta_min", 56, Field::Scaled32},
    {"extra_stamina_delta_max", 60, Field::Scaled32},
    {"effort_max_delta_factor", 64, Field::Scaled32},
    {"effort_min_delta_factor", 68, Field::Scaled32}, {"random_seed", 72, Field::Raw32},
    {"new_dash_power_rate_delta_min", 76, Field::Scaled32},
    {"new_dash_power_rate_delta_max", 80, Field::Scaled32},
    {"new_stamina_inc_max_delta_factor", 84, Field::Scaled32},
    {"kick_power_rate_delta_min", 88, Field::Scaled32},
    {"kick_power_rate_delta_max", 92, Field::Scaled32},
    {"foul_detect_probability_delta_factor", 96, Field::Scaled32},
    {"catchable_area_l_stretch_min", 100, Field::Scaled32},
    {"catchable_area_l_stretch_max", 104, Field::Scaled32},
    {"allow_mult_default_type", 112, Field::Raw16},
};

// player_type_t (88 bytes): id, then the fields in the order of the text player_type;
// the seven spare longs after them are left out (the server never clears them).
constexpr ParamField kPlayerType[] = {
    {"id", 0, Field::Raw16},
    {"player_speed_max", 4, Field::Scaled32}, {"stamina_inc_max", 8, Field::Scaled32},
    {"player_decay", 12, Field::Scaled32}, {"inertia_moment", 16, Field::Scaled32},
    {"dash_power_rate", 20, Field::Scaled32}, {"player_size", 24, Field::Scaled32},
    {"kickable_margin", 28, Field::Scaled32}, {"kick_rand", 32, Field::Scaled32},
    {"extra_stamina", 36, Field::Scaled32}, {"effort_max", 40, Field::Scaled32},
    {"effort_min", 44, Field::Scaled32}, {"kick_power_rate", 48, Field::Scaled32},
    {"foul_detect_probability", 52, Field::Scaled32},
    {"catchable_area_l_stretch", 56, Field::Scaled32},
};

template <std::size_t N>
std::optional<DecodeError> decode_fields(std::string_view bytes, std::size_t size, std::string_view what,
                                         const ParamField (&fields)[N], model::ParamSet& out) {
  if (auto e = need(bytes, size, what)) return e;
  const BigEndian be{bytes};
  out.values.clear();
  for (const ParamField& f : fields) {
    double v = 0;
    switch (f.kind) {
      case Field::Scaled32: v = be.scaled(f.offset); break;
      case Field::Raw16: v = be.i16(f.offset); break;
      case Field::Raw32: v = be.i32(f.offset); break;
    }
    out.values.emplace(f.name, v);
  }
  return std::nullopt;
}

// ---- datagrams ----
DecodeOutcome failed(const DecodeError& e, std::size_t base, std::string_view what) {
  return {DecodeOutcome::Error, std::string(what) + ": " + e.message + " (at byte " +
                                    std::to_string(base + e.offset) + ")"};
}

// msginfo_t: short board, then up to 2048 bytes of text, NUL-terminated when shorter.
DecodeOutcome apply_msg(std::string_view datagram, std::size_t union_at, Timeline& timeline) {
  if (auto e = need(datagram, union_at + 2, "msg board")) return failed(*e, 0, "binary msg");
  const int board = BigEndian{datagram}.i16(union_at);
  std::string_view text = datagram.substr(union_at + 2, 2048);
  text = text.substr(0, text.find('\0'));
  // A binary msg has no time of its own: it belongs to the last show.
  const int cycle = timeline.empty() ? 0 : timeline.key(timeline.size() - 1).cycle;
  if (auto change = parse_change_player_type(text, cycle)) timeline.set_player_type_of(*change);
  timeline.add_message(ServerMessage{cycle, board, std::string(text), 0});
  return {DecodeOutcome::Message, {}};
}

DecodeOutcome ignored(DispMode mode) {
  return {DecodeOutcome::Ignored, "binary mode " + std::to_string(static_cast<int>(mode))};
}

}  // namespace

bool looks_binary(std::string_view d) { return d.size() >= 2 && d[0] == '\0' && d[1] != '\0'; }

std::optional<int> binary_version_of(std::string_view d) {
  if (d.size() == kDispInfoV1Bytes) return 1;
  if (d.size() == kDispInfoV2Bytes) return 2;
  return std::nullopt;
}

std::optional<DispMode> binary_mode_of(std::string_view d) {
  if (!looks_binary(d)) return std::nullopt;
  const int mode = BigEndian{d}.i16(0);
  if (mode < 0 || mode > static_cast<int>(DispMode::PlayerParams)) return std::nullopt;
  return static_cast<DispMode>(mode);
}

std::optional<std::string_view> binary_msg_text(std::string_view d) {
  const auto version = binary_version_of(d);
  if (!version || binary_mode_of(d) != DispMode::Msg) return std::nullopt;
  std::string_view text = d.substr(*version == 1 ? 4 : 6, 2048);
  return text.substr(0, text.find('\0'));
}

std::optional<DecodeError> decode_team_pair(std::string_view bytes, std::array<model::Team, 2>& out) {
  if (auto e = need(bytes, kTeamPairBytes, "team_t[2]")) return e;
  const BigEndian be{bytes};
  for (std::size_t k = 0; k < 2; ++k) {
    // 16 name bytes, NUL-padded; a 16-character name has no NUL.
    std::string_view name = bytes.substr(18 * k, 16);
    name = name.substr(0, name.find('\0'));
    out[k] = model::Team{std::string(name), be.i16(18 * k + 16), std::nullopt};
  }
  return std::nullopt;
}

std::optional<DecodeError> decode_showinfo_v1(std::string_view bytes, model::WorldState& out) {
  if (auto e = need(bytes, kShowInfoV1Bytes, "showinfo_t")) return e;
  const BigEndian be{bytes};
  model::WorldState w;
  if (auto e = play_mode_at(bytes, 0, w.play_mode)) return e;
  if (auto e = decode_team_pair(bytes.substr(2), w.teams)) return at(2 + e->offset, e->message);
  // pos_t[23] at 38: short enable(state), side, unum, angle, x, y; element 0 is the ball.
  w.ball.position = {be.i16(38 + 8) / kShowInfoScale1, be.i16(38 + 10) / kShowInfoScale1};
  for (int i = 0; i < 2 * model::kMaxPlayersPerSide; ++i) {
    const std::size_t p = 38 + 12 * static_cast<std::size_t>(i + 1);
    const model::Side side = i < model::kMaxPlayersPerSide ? model::Side::Left : model::Side::Right;
    const int unum = i % model::kMaxPlayersPerSide + 1;
    const int sent_side = be.i16(p + 2), sent_unum = be.i16(p + 4);
    if (sent_side != static_cast<int>(side) || sent_unum != unum)
      return at(p + 2, "player slot " + std::to_string(i) + " says side " + std::to_string(sent_side) +
                           " unum " + std::to_string(sent_unum));
    model::Player& pl = w.players[static_cast<std::size_t>(i)];
    pl.state = be.u16(p);
    pl.body_deg = be.i16(p + 6);
    pl.position = {be.i16(p + 8) / kShowInfoScale1, be.i16(p + 10) / kShowInfoScale1};
    pl.velocity = model::Vec2::Zero();
  }
  w.cycle = cycle_at(be, 314);
  out = std::move(w);
  return std::nullopt;
}

std::optional<DecodeError> decode_short_showinfo_v2(std::string_view bytes, model::WorldState& out) {
  if (auto e = need(bytes, kShortShowInfoV2Bytes, "short_showinfo_t2")) return e;
  const BigEndian be{bytes};
  out.ball.position = {be.scaled(0), be.scaled(4)};
  out.ball.velocity = {be.scaled(8), be.scaled(12)};
  for (int i = 0; i < 2 * model::kMaxPlayersPerSide; ++i) {
    // player_t, 64 bytes: short mode(state), type; long x, y, vx, vy, body, neck,
    // view width; short view quality, 2 pad; long stamina, effort, recovery; 8 counters.
    const std::size_t p = 16 + 64 * static_cast<std::size_t>(i);
    model::Player& pl = out.players[static_cast<std::size_t>(i)];
    pl = model::Player{};
    pl.side = i < model::kMaxPlayersPerSide ? model::Side::Left : model::Side::Right;
    pl.unum = i % model::kMaxPlayersPerSide + 1;
    pl.state = be.u16(p);
    pl.type_id = be.i16(p + 2);
    pl.position = {be.scaled(p + 4), be.scaled(p + 8)};
    pl.velocity = {be.scaled(p + 12), be.scaled(p + 16)};
    pl.body_deg = degrees_from_scaled_radians(be.i32(p + 20));
    pl.neck_deg = degrees_from_scaled_radians(be.i32(p + 24));
    pl.view_width_deg = degrees_from_scaled_radians(be.i32(p + 28));
    pl.view_high = be.i16(p + 32) != 0;
    pl.stamina = be.scaled(p + 36);
    pl.effort = be.scaled(p + 40);
    pl.recovery = be.scaled(p + 44);
    using model::Counter;
    constexpr Counter kOrder[] = {Counter::Kick, Counter::Dash, Counter::Turn, Counter::Say,
                                  Counter::TurnNeck, Counter::Catch, Counter::Move, Counter::ChangeView};
    for (std::size_t c = 0; c < std::size(kOrder); ++c)
      pl.counters[static_cast<std::size_t>(kOrder[c])] = be.i16(p + 48 + 2 * c);
  }
  out.cycle = cycle_at(be, 1424);
  return std::nullopt;
}

std::optional<DecodeError> decode_showinfo_v2(std::string_view bytes, model::WorldState& out) {
  if (auto e = need(bytes, kShowInfoV2Bytes, "showinfo_t2")) return e;
  model::WorldState w;
  if (auto e = play_mode_at(bytes, 0, w.play_mode)) return e;
  if (auto e = decode_team_pair(bytes.substr(2), w.teams)) return at(2 + e->offset, e->message);
  if (auto e = decode_short_showinfo_v2(bytes.substr(40), w)) return at(40 + e->offset, e->message);
  out = std::move(w);
  return std::nullopt;
}

std::optional<DecodeError> decode_server_params(std::string_view bytes, model::ParamSet& out) {
  return decode_fields(bytes, kServerParamsBytes, "server_params_t", kServerParams, out);
}
std::optional<DecodeError> decode_player_params(std::string_view bytes, model::ParamSet& out) {
  return decode_fields(bytes, kPlayerParamsBytes, "player_params_t", kPlayerParams, out);
}
std::optional<DecodeError> decode_player_type(std::string_view bytes, model::ParamSet& out) {
  return decode_fields(bytes, kPlayerTypeBytes, "player_type_t", kPlayerType, out);
}

DecodeOutcome apply_binary_datagram(std::string_view datagram, Timeline& timeline) {
  const auto version = binary_version_of(datagram);
  if (!version)
    return {DecodeOutcome::Error, "binary datagram of " + std::to_string(datagram.size()) +
                                      " bytes: v1 sends " + std::to_string(kDispInfoV1Bytes) + ", v2 " +
                                      std::to_string(kDispInfoV2Bytes) + " (at byte 0)"};
  return apply_binary_datagram(datagram, *version, timeline);
}

DecodeOutcome apply_binary_datagram(std::string_view datagram, int version, Timeline& timeline) {
  const std::string kind = "binary v" + std::to_string(version);
  if (version != 1 && version != 2) return {DecodeOutcome::Error, kind + ": no such binary protocol"};
  if (auto e = need(datagram, 2, "the mode")) return failed(*e, 0, kind);
  const int mode_id = BigEndian{datagram}.i16(0);
  // v1: the union right after the mode; v2: after 2 bytes of padding.
  const std::size_t union_at = version == 1 ? 2 : 4;
  if (datagram.size() < union_at) return failed(*need(datagram, union_at, "the mode"), 0, kind);
  const std::string_view body = datagram.substr(union_at);
  const auto mode = static_cast<DispMode>(mode_id);
  switch (mode) {
    case DispMode::Show: {
      thread_local model::WorldState world;
      const auto e = version == 1 ? decode_showinfo_v1(body, world) : decode_showinfo_v2(body, world);
      if (e) return failed(*e, union_at, kind + " show");
      timeline.append_show(world);
      return {DecodeOutcome::Show, {}};
    }
    case DispMode::Msg: return apply_msg(datagram, union_at, timeline);
    case DispMode::NoInfo:
    case DispMode::Draw:  // drawinfo_t: points, circles, lines; nothing in the timeline holds them
    case DispMode::Blank: return ignored(mode);
    case DispMode::ServerParams:
    case DispMode::PlayerParams:
    case DispMode::PlayerType: {
      if (version == 1) break;  // dispinfo_t has no such member
      model::ParamSet numbers;
      if (mode == DispMode::PlayerType) {
        if (auto e = decode_player_type(body, numbers)) return failed(*e, union_at, kind + " player_type");
        const model::PlayerType type = player_type_from(numbers);
        if (type.id < 0 || type.id > 1000)
          return {DecodeOutcome::Error, kind + " player_type: id " + std::to_string(type.id) +
                                            " out of range (at byte " + std::to_string(union_at) + ")"};
        timeline.set_player_type(type, std::move(numbers));
        return {DecodeOutcome::PlayerType, {}};
      }
      if (mode == DispMode::ServerParams) {
        if (auto e = decode_server_params(body, numbers)) return failed(*e, union_at, kind + " server params");
        timeline.set_server_params(std::move(numbers), {});
      } else {
        if (auto e = decode_player_params(body, numbers)) return failed(*e, union_at, kind + " player params");
        timeline.set_player_params(std::move(numbers), {});
      }
      return {DecodeOutcome::Params, {}};
    }
    default: break;
  }
  return {DecodeOutcome::Error, kind + ": mode " + std::to_string(mode_id) +
                                    " is not sent in this protocol (at byte 0)"};
}

}  // namespace monitor
