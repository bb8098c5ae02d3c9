#include "app/view/decision_strip_owner.h"

#include "app/view/formations.h"
#include "app/view/timeline_source.h"

namespace fieldlens::view {

bool DecisionStripOwner::in_step(const monitor::Timeline* timeline, const SeriesConfig& wanted) const {
  if (!series_ || timeline_.get() != timeline) return false;
  const SeriesConfig& has = series_->config();
  return has.params == wanted.params && has.formations[0].name == wanted.formations[0].name &&
         has.formations[1].name == wanted.formations[1].name;
}

bool DecisionStripOwner::update(const std::shared_ptr<const monitor::Timeline>& timeline, const ViewState& view,
                                bool loading) {
  const auto* formations = formations_for(view);
  if (!formations) return false;
  SeriesConfig wanted{*formations, model_params(view)};
  bool changed = false;
  if (!in_step(timeline.get(), wanted)) {
    series_.reset();  // its thread stops before the next one starts
    timeline_ = timeline;
    series_ = std::make_unique<DecisionSeries>(std::make_shared<TimelineSource>(timeline_), std::move(wanted), loading);
    seen_ = 0;
    ++generation_;
    changed = true;
  }
  if (series_->size() != seen_) {  // the strip fills in
    seen_ = series_->size();
    changed = true;
  }
  return changed;
}

void DecisionStripOwner::resume() {
  if (series_ && series_->held()) series_->resume();
}

}  // namespace fieldlens::view
