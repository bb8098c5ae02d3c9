#include "monitor/game_boundary.h"

#include "model/world_state.h"
#include "monitor/binary_monitor.h"
#include "monitor/fast_show.h"
#include "monitor/sexpr.h"
#include "monitor/show_decoder.h"

namespace monitor {
namespace {

// One side's name changed from a known one to another known one. A name appearing (a
// team connecting during before_kick_off) or going blank is not a new game by itself.
bool renamed(const std::string& before, const std::string& now) {
  return !before.empty() && !now.empty() && before != now;
}

std::string teams_text(const std::string& left, const std::string& right) {
  return (left.empty() ? "?" : left) + " vs " + (right.empty() ? "?" : right);
}

}  // namespace

std::optional<ShowFacts> show_facts(std::string_view datagram) {
  thread_local model::WorldState world;  // reused, as apply_datagram does
  if (looks_binary(datagram)) {
    if (binary_mode_of(datagram) != DispMode::Show) return std::nullopt;
    const auto version = binary_version_of(datagram);
    if (!version) return std::nullopt;
    // v1: the union right after the mode short; v2: after 2 bytes of padding.
    const std::string_view body = datagram.substr(*version == 1 ? 2 : 4);
    if (*version == 1 ? decode_showinfo_v1(body, world) : decode_showinfo_v2(body, world)) return std::nullopt;
  } else {
    const std::string_view text = sexpr::trim_message(datagram);
    if (!text.starts_with("(show ")) return std::nullopt;
    bool had_pm = false, had_tm = false;
    if (!fast_decode_show(text, world, model::PlayMode::BeforeKickOff, {}, had_pm, had_tm) &&
        decode_show(text, world, model::PlayMode::BeforeKickOff, {}))
      return std::nullopt;
  }
  return ShowFacts{world.cycle, world.play_mode, world.teams[0].name, world.teams[1].name};
}

GameVerdict GameBoundary::begin_game(std::string reason) {
  GameVerdict verdict{GameVerdict::NewGame, std::move(reason), seen_show_ ? newest_cycle_ : -1};
  seen_show_ = false;
  left_.clear();
  right_.clear();
  return verdict;
}

void GameBoundary::adopt(const ShowFacts& show) {
  seen_show_ = true;
  newest_cycle_ = show.cycle;
  newest_mode_ = show.play_mode;
  if (!show.left_team.empty()) left_ = show.left_team;
  if (!show.right_team.empty()) right_ = show.right_team;
}

GameVerdict GameBoundary::on_handshake() {
  if (!seen_show_) return {};
  return begin_game("the server answered a new handshake");  // a restarted server
}

GameVerdict GameBoundary::on_show(const ShowFacts& show) {
  if (!seen_show_) {
    adopt(show);
    return {};
  }
  if (show.cycle < newest_cycle_) {
    if (newest_cycle_ - show.cycle <= kReorderWindowCycles) return {GameVerdict::Late, {}, -1};
    GameVerdict v = begin_game("the cycle went back from " + std::to_string(newest_cycle_) + " to " +
                               std::to_string(show.cycle));
    adopt(show);
    return v;
  }
  if (renamed(left_, show.left_team) || renamed(right_, show.right_team)) {
    GameVerdict v = begin_game("the teams changed from " + teams_text(left_, right_) + " to " +
                               teams_text(show.left_team, show.right_team));
    adopt(show);
    return v;
  }
  // Time advances with every play_on show, so a second play_on show of the same cycle is
  // a copy. (Stoppages repeat a cycle, often byte for byte: such a copy cannot be told
  // from the server's own repeat, and is kept as one.)
  if (show.cycle == newest_cycle_ && show.play_mode == model::PlayMode::PlayOn &&
      newest_mode_ == model::PlayMode::PlayOn)
    return {GameVerdict::Duplicate, {}, -1};
  adopt(show);
  return {};
}

}  // namespace monitor
