#pragma once
// The decision strip under the scrubber, as numbers: one column per pixel, each summing up
// the shows whose scrubber x falls in it. Pure, so tests check the strip without pixels.
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "app/view/decision_series.h"

namespace fieldlens::view {

struct StripColumn {
  bool computed = false;                   // some show of the column has its entry yet
  std::optional<model::Side> possession;   // the side that has the ball in most of its shows
  std::optional<model::OffensiveAction> action;  // the most telling: shoot > pass > dribble > hold
  double max_s = std::numeric_limits<double>::quiet_NaN();  // the holder's highest S
  bool shot = false;                       // a run of shoot decisions starts here
  bool recorded_shot = false;              // a run of shows with the ball heading into a goal starts here
};

// `columns` columns over a bar of `shows` shows (the source's size; the series may hold fewer
// while it is still being computed), mapped as scrub_x maps them.
std::vector<StripColumn> strip_columns(const DecisionSeries& series, std::size_t shows, int columns);

// The first shows of each run of shoot decisions.
std::vector<std::size_t> shot_shows(const DecisionSeries& series);
// The first shows of each run of shows whose recorded ball heads into a goal (played shots).
std::vector<std::size_t> recorded_shot_shows(const DecisionSeries& series);

// The hover text of show `index`: "cycle 1234  l9 pass to 7  S 0.042" ("... not computed yet").
std::string strip_hover_text(const DecisionSeries& series, const ShowSource& source, std::size_t index);

}  // namespace fieldlens::view
