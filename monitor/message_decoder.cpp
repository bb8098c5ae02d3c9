#include "monitor/message_decoder.h"

#include "monitor/binary_monitor.h"
#include "monitor/fast_show.h"
#include "monitor/sexpr.h"
#include "monitor/show_decoder.h"

namespace monitor {
namespace {

DecodeOutcome failed(const DecodeError& e, std::string_view what) {
  return {DecodeOutcome::Error,
          std::string(what) + ": " + e.message + " (at byte " + std::to_string(e.offset) + ")"};
}

// The first atom after the opening parenthesis, without tokenising the rest.
std::string_view head_of(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size() && (text[i] == ' ' || text[i] == '\n' || text[i] == '\r' || text[i] == '\t')) ++i;
  if (i >= text.size() || text[i] != '(') return {};
  const std::size_t start = ++i;
  while (i < text.size() && text[i] != ' ' && text[i] != '(' && text[i] != ')' && text[i] != '"' &&
         text[i] != '\0' && text[i] != '\n')
    ++i;
  return text.substr(start, i - start);
}

}  // namespace

DecodeOutcome apply_datagram(std::string_view raw, Timeline& timeline) {
  if (looks_binary(raw)) return apply_binary_datagram(raw, timeline);  // v1 / v2 monitors
  const std::string_view text = sexpr::trim_message(raw);
  const std::string_view head = head_of(text);
  if (head.empty()) {
    if (text.empty()) return {DecodeOutcome::Ignored, "empty message"};
    return {DecodeOutcome::Error, "not an S-expression message (at byte 0)"};
  }
  if (head == "show") {
    thread_local model::WorldState world;  // reused: no per-show construction
    bool had_pm = false, had_tm = false;
    const model::PlayMode mode = timeline.current_play_mode();
    const std::array<model::Team, 2> teams = timeline.current_teams();
    if (!fast_decode_show(text, world, mode, teams, had_pm, had_tm)) {
      if (auto e = decode_show(text, world, mode, teams)) return failed(*e, "show");
    }
    timeline.append_show(world);
    return {DecodeOutcome::Show, {}};
  }
  if (head == "msg") {
    DecodedMsg msg;
    if (auto e = decode_msg(text, msg)) return failed(*e, "msg");
    if (auto change = parse_change_player_type(msg.text, msg.cycle)) timeline.set_player_type_of(*change);
    timeline.add_message(ServerMessage{msg.cycle, msg.board, std::string(msg.text), 0});
    return {DecodeOutcome::Message, {}};
  }
  if (head == "server_param" || head == "player_param" || head == "player_type") {
    std::string_view name;
    model::ParamSet numbers;
    StringParams strings;
    if (auto e = decode_param_list(text, name, numbers, strings)) return failed(*e, head);
    if (head == "player_type") {
      if (!numbers.has("id")) return {DecodeOutcome::Error, "player_type: no (id N)"};
      const model::PlayerType type = player_type_from(numbers);
      if (type.id < 0 || type.id > 1000) return {DecodeOutcome::Error, "player_type: id out of range"};
      timeline.set_player_type(type, std::move(numbers));
      return {DecodeOutcome::PlayerType, {}};
    }
    if (head == "server_param") timeline.set_server_params(std::move(numbers), std::move(strings));
    else timeline.set_player_params(std::move(numbers), std::move(strings));
    return {DecodeOutcome::Params, {}};
  }
  if (head == "playmode") {
    int cycle = 0;
    model::PlayMode mode{};
    if (auto e = decode_playmode_line(text, cycle, mode)) return failed(*e, "playmode");
    timeline.note_play_mode(cycle, mode);
    return {DecodeOutcome::PlayMode, {}};
  }
  if (head == "team") {
    int cycle = 0;
    model::Team left, right;
    if (auto e = decode_team_line(text, cycle, left, right)) return failed(*e, "team");
    timeline.note_teams(cycle, left, right);
    return {DecodeOutcome::Teams, {}};
  }
  if (head == "error" || head == "ok" || head == "warning" || head == "init") {
    return {DecodeOutcome::Reply, std::string(text)};
  }
  // Unknown kinds are skipped, but only when they are well-formed (not a cut record).
  sexpr::Reader reader(text);
  while (true) {
    const sexpr::Token t = reader.next();
    if (t.kind == sexpr::TokenKind::End) break;
    if (t.kind == sexpr::TokenKind::Error)
      return {DecodeOutcome::Error, std::string(head.substr(0, 64)) + ": " + std::string(reader.error()) +
                                        " (at byte " + std::to_string(reader.error_offset()) + ")"};
  }
  return {DecodeOutcome::Ignored, std::string(head.substr(0, 64))};
}

}  // namespace monitor
