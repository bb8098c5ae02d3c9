#include "monitor/log_summary.h"

namespace monitor {

LogSummary summarize(const Timeline& t) { return summarize(t, show_cycles(t)); }

LogSummary summarize(const Timeline& t, const ShowCycles& shows) {
  LogSummary s;
  const auto teams = t.current_teams();  // after the log's last (team ..) line
  s.left_team = teams[0].name;
  s.right_team = teams[1].name;
  s.left_score = teams[0].score;
  s.right_score = teams[1].score;
  s.left_penalties = teams[0].penalties;
  s.right_penalties = teams[1].penalties;
  s.shows = shows.count;
  s.first_cycle = shows.first_cycle;
  s.last_cycle = shows.last_cycle;
  for (const PlayModeChange& c : t.play_mode_changes()) {
    const std::string_view name = model::play_mode_name(c.mode);
    ++s.play_modes[name.empty() ? std::string("null") : std::string(name)];
    if (c.mode == model::PlayMode::AfterGoal_Left) ++s.left_goals;
    if (c.mode == model::PlayMode::AfterGoal_Right) ++s.right_goals;
  }
  return s;
}

}  // namespace monitor
