#include "app/view/decision_strip.h"

#include <array>
#include <cmath>
#include <cstdio>

namespace fieldlens::view {
namespace {

int rank(model::OffensiveAction action) {
  switch (action) {
    case model::OffensiveAction::Shoot: return 3;
    case model::OffensiveAction::Pass: return 2;
    case model::OffensiveAction::Dribble: return 1;
    case model::OffensiveAction::Hold: return 0;
  }
  return 0;
}

bool is_shot(const ShowDecision& d) { return d.action == model::OffensiveAction::Shoot; }
bool starts_recorded_shot(const DecisionSeries& s, std::size_t i) {
  return s[i].ball_into_goal && (i == 0 || s[i - 1].ball_into_goal != s[i].ball_into_goal);
}

}  // namespace

std::vector<StripColumn> strip_columns(const DecisionSeries& series, std::size_t shows, int columns) {
  std::vector<StripColumn> out(columns > 0 ? static_cast<std::size_t>(columns) : 0);
  if (out.empty() || shows == 0) return out;
  std::vector<std::array<int, 3>> possession_counts(out.size(), {0, 0, 0});  // l, r, none
  const std::size_t n = std::min(series.size(), shows);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = shows <= 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(shows - 1);
    const std::size_t c = std::min(out.size() - 1, static_cast<std::size_t>(t * static_cast<double>(out.size() - 1) + 0.5));
    const ShowDecision& d = series[i];
    StripColumn& col = out[c];
    col.computed = true;
    ++possession_counts[c][d.possession ? model::side_index(*d.possession) : 2];
    if (d.action && (!col.action || rank(*d.action) > rank(*col.action))) col.action = d.action;
    if (!std::isnan(d.holder_s) && (std::isnan(col.max_s) || d.holder_s > col.max_s)) col.max_s = d.holder_s;
    if (is_shot(d) && (i == 0 || !is_shot(series[i - 1]))) col.shot = true;
    if (starts_recorded_shot(series, i)) col.recorded_shot = true;
  }
  for (std::size_t c = 0; c < out.size(); ++c) {
    const auto& k = possession_counts[c];
    if (k[0] + k[1] == 0) continue;
    if (k[0] >= k[1] && k[0] >= k[2]) out[c].possession = model::Side::Left;
    else if (k[1] > k[0] && k[1] >= k[2]) out[c].possession = model::Side::Right;
  }
  return out;
}

std::vector<std::size_t> shot_shows(const DecisionSeries& series) {
  std::vector<std::size_t> out;
  const std::size_t n = series.size();
  for (std::size_t i = 0; i < n; ++i)
    if (is_shot(series[i]) && (i == 0 || !is_shot(series[i - 1]))) out.push_back(i);
  return out;
}

std::vector<std::size_t> recorded_shot_shows(const DecisionSeries& series) {
  std::vector<std::size_t> out;
  const std::size_t n = series.size();
  for (std::size_t i = 0; i < n; ++i)
    if (starts_recorded_shot(series, i)) out.push_back(i);
  return out;
}

std::string strip_hover_text(const DecisionSeries& series, const ShowSource& source, std::size_t index) {
  char buffer[160];
  const int cycle = index < source.size() ? source.cycle(index) : 0;
  if (index >= series.size()) {
    std::snprintf(buffer, sizeof buffer, "cycle %d  (decision not computed yet)", cycle);
    return buffer;
  }
  const ShowDecision& d = series[index];
  const char* shot = !d.ball_into_goal ? "" : *d.ball_into_goal == model::Side::Left ? "  ball heading into r's goal"
                                                                                  : "  ball heading into l's goal";
  if (!d.holder) {
    std::snprintf(buffer, sizeof buffer, "cycle %d  %s%s", cycle, describe(d).c_str(), shot);
    return buffer;
  }
  std::snprintf(buffer, sizeof buffer, "cycle %d  %c%d %s  S %.3f%s", cycle,
                d.holder->side == model::Side::Left ? 'l' : 'r', d.holder->unum, describe(d).c_str(),
                d.holder_s, shot);
  return buffer;
}

}  // namespace fieldlens::view
