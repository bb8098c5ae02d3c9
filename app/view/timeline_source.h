#pragma once
// The views' ShowSource over a monitor::Timeline (a loaded log or a live connection).
#include <memory>

#include "app/view/show_source.h"
#include "monitor/timeline.h"

namespace fieldlens::view {

class TimelineSource final : public ShowSource {
 public:
  explicit TimelineSource(std::shared_ptr<const monitor::Timeline> timeline);
  std::size_t size() const override;
  model::WorldState world(std::size_t index) const override;
  int cycle(std::size_t index) const override;
  std::vector<TimelineMark> marks() const override;
  model::FieldGeometry geometry() const override;
  model::PlayerTypes player_types() const override;
  model::MotionParams motion_params() const override;
  const monitor::Timeline& timeline() const { return *timeline_; }

 private:
  std::shared_ptr<const monitor::Timeline> timeline_;
};

// Goals (a score went up) and play-mode changes, in show order.
std::vector<TimelineMark> timeline_marks(const monitor::Timeline& timeline);

}  // namespace fieldlens::view
