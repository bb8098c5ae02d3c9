#pragma once
// Keeps the decision strip's DecisionSeries in step with the timeline shown and the model the
// view asks for: a new series (and its thread) whenever the timeline, the formations or any
// model parameter (view.params: shoot threshold, d_unit, press radius, the xi rules, trust,
// the f override ...) changes, so the strip never shows decisions of another model.
#include <cstddef>
#include <memory>

#include "app/view/decision_series.h"
#include "app/view/view_state.h"
#include "monitor/timeline.h"

namespace fieldlens::view {

class DecisionStripOwner {
 public:
  // Once a frame. A series made while `loading` is held until resume() (launch time).
  // True when the strip has something new to show: a new series, or more entries.
  bool update(const std::shared_ptr<const monitor::Timeline>& timeline, const ViewState& view, bool loading);
  // Lets a held series start: once the whole log is on screen.
  void resume();
  // The series to draw (none without an embedded formation).
  const DecisionSeries* series() const { return series_.get(); }
  // The series has fewer entries than the source has shows (it is still filling in).
  bool filling(std::size_t source_size) const { return series_ && series_->size() < source_size; }
  // How many series were made so far (each restart adds one).
  std::size_t generation() const { return generation_; }

 private:
  bool in_step(const monitor::Timeline* timeline, const SeriesConfig& wanted) const;

  std::unique_ptr<DecisionSeries> series_;
  std::shared_ptr<const monitor::Timeline> timeline_;
  std::size_t seen_ = 0;
  std::size_t generation_ = 0;
};

}  // namespace fieldlens::view
