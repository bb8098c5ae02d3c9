#pragma once
// What `fieldlens info` reports about a loaded game: teams, final score, shows, cycles,
// play-mode counts and goals.
#include <map>
#include <optional>
#include <string>

#include "model/team.h"
#include "monitor/show_cycles.h"
#include "monitor/timeline.h"

namespace monitor {

struct LogSummary {
  std::string left_team, right_team;
  int left_score = 0, right_score = 0;
  std::optional<model::PenaltyScore> left_penalties, right_penalties;
  std::size_t shows = 0;
  int first_cycle = 0, last_cycle = 0;
  std::map<std::string, int> play_modes;  // name -> times the game entered it
  int left_goals = 0, right_goals = 0;    // goal_l / goal_r play modes
  bool operator==(const LogSummary&) const = default;
};

LogSummary summarize(const Timeline& timeline);
// The same from a timeline whose shows were counted, not stored (scan_rcg_file): the teams
// and play modes from `timeline`, the shows from `shows`.
LogSummary summarize(const Timeline& timeline, const ShowCycles& shows);

}  // namespace monitor
