#include "app/view/shot_marks.h"

#include "app/view/shot_jump.h"

namespace fieldlens::view {

std::vector<ShotMark> shot_marks(const AnalysisResult& result, const ShowSource& source) {
  std::vector<ShotMark> marks;
  for (const analysis::ShotRow& r : result.rows) {
    ShotJump at;
    at.show = r.show;
    at.cycle = r.cycle;
    if (const auto show = shot_show(source, at)) marks.push_back({*show, r.cycle, r.goal});
  }
  return marks;
}

}  // namespace fieldlens::view
