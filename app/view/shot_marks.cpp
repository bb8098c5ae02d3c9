#include "app/view/shot_marks.h"

#include <cstdio>

#include "app/view/shot_jump.h"

namespace fieldlens::view {

std::vector<ShotMark> shot_marks(const AnalysisResult& result, const ShowSource& source) {
  std::vector<ShotMark> marks;
  for (std::size_t i = 0; i < result.rows.size(); ++i) {
    const analysis::ShotRow& r = result.rows[i];
    ShotJump at;
    at.show = r.show;
    at.cycle = r.cycle;
    if (const auto show = shot_show(source, at)) marks.push_back({*show, r.cycle, r.goal, i});
  }
  return marks;
}

std::string shot_mark_text(const analysis::ShotRow& r) {
  char buffer[128];
  char xg[16] = "-";
  if (r.xg) std::snprintf(xg, sizeof xg, "%.3f", *r.xg);
  std::snprintf(buffer, sizeof buffer, "shot %c%d  d %.1f  S %.4f  xG %s  %s", r.side, r.unum, r.d, r.s, xg,
                r.outcome.c_str());
  return buffer;
}

}  // namespace fieldlens::view
