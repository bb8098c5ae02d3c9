#include "monitor/game_boundary.h"

#include <charconv>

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

// Reads "(show T (pm N) (tm L R" off the front of `text`, the header every monitor show
// starts with (doc §4), and checks only that the rest closes it: the client looks at every
// show, and a full decode here would double its work per show (the body's values are the
// decoder's to judge when the sink applies the datagram). nullopt for any other layout.
class HeaderReader {
 public:
  explicit HeaderReader(std::string_view text) : rest_(text) {}
  bool literal(std::string_view s) {
    if (!rest_.starts_with(s)) return false;
    rest_.remove_prefix(s.size());
    return true;
  }
  bool integer(int& value) {
    const auto [end, ec] = std::from_chars(rest_.data(), rest_.data() + rest_.size(), value);
    if (ec != std::errc{}) return false;
    rest_.remove_prefix(static_cast<std::size_t>(end - rest_.data()));
    return true;
  }
  bool name(std::string& out) {  // an atom; "null" is no team, as the decoders read it
    std::size_t n = 0;
    while (n < rest_.size() && rest_[n] != ' ' && rest_[n] != '(' && rest_[n] != ')' && rest_[n] != '\0') ++n;
    if (n == 0) return false;
    const std::string_view atom = rest_.substr(0, n);
    out = atom == "null" ? std::string() : std::string(atom);
    rest_.remove_prefix(n);
    return true;
  }

 private:
  std::string_view rest_;
};

// The text is one whole S-expression: its first parenthesis closes at its last byte. A
// cut show never closes, shows run together close early; a scan is cheap next to a decode.
bool one_expression(std::string_view text) {
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '(') ++depth;
    else if (text[i] == ')' && --depth == 0) return i + 1 == text.size();
  }
  return false;
}

std::optional<ShowFacts> text_show_header(std::string_view text) {
  HeaderReader r(text);
  ShowFacts f;
  int pm = 0;
  if (!r.literal("(show ") || !r.integer(f.cycle) || !r.literal(" (pm ") || !r.integer(pm) || !r.literal(") (tm ") ||
      !r.name(f.left_team) || !r.literal(" ") || !r.name(f.right_team) || !r.literal(" "))
    return std::nullopt;
  const auto mode = model::play_mode_from_id(pm);
  if (!mode || !one_expression(text)) return std::nullopt;
  f.play_mode = *mode;
  return f;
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
    if (auto facts = text_show_header(text)) return facts;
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
