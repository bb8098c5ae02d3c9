#pragma once
// The open log's shots (app/view/shot_analysis.h) as marks on the decision strip: each at its
// kick's show, goals apart. Pure, so tests check the marks without pixels.
#include <cstddef>
#include <string>
#include <vector>

#include "app/view/shot_analysis.h"
#include "app/view/show_source.h"

namespace fieldlens::view {

struct ShotMark {
  std::size_t show = 0;
  int cycle = 0;
  bool goal = false;
  std::size_t row = 0;  // in result.rows
  bool operator==(const ShotMark&) const = default;
};

// The shots of `result` that `source` holds (a row whose kick is not in it is left out), in
// row order.
std::vector<ShotMark> shot_marks(const AnalysisResult& result, const ShowSource& source);

// The strip's hover text for a row: "shot l9  d 6.4  S 0.0189  xG 0.942  goal".
std::string shot_mark_text(const analysis::ShotRow& row);

}  // namespace fieldlens::view
