#include "app/view/timeline_source.h"

#include <algorithm>
#include <string>

namespace fieldlens::view {

TimelineSource::TimelineSource(std::shared_ptr<const monitor::Timeline> timeline)
    : timeline_(std::move(timeline)) {}

std::size_t TimelineSource::size() const { return timeline_->size(); }
model::WorldState TimelineSource::world(std::size_t index) const { return timeline_->world(index); }
int TimelineSource::cycle(std::size_t index) const { return timeline_->key(index).cycle; }
std::vector<TimelineMark> TimelineSource::marks() const { return timeline_marks(*timeline_); }
model::FieldGeometry TimelineSource::geometry() const { return timeline_->geometry(); }
model::PlayerTypes TimelineSource::player_types() const { return timeline_->player_types(); }
model::MotionParams TimelineSource::motion_params() const {
  return model::motion_params_from(timeline_->params().server);
}

std::vector<TimelineMark> timeline_marks(const monitor::Timeline& timeline) {
  std::vector<TimelineMark> marks;
  for (const monitor::PlayModeChange& c : timeline.play_mode_changes())
    marks.push_back({TimelineMark::Kind::PlayMode, c.show_index, c.cycle, std::string(model::play_mode_name(c.mode))});
  int left = 0, right = 0;
  for (const monitor::ScoreChange& s : timeline.score_changes()) {
    if (s.left.score > left || s.right.score > right) {
      marks.push_back({TimelineMark::Kind::Goal, s.show_index, s.cycle,
                       "goal " + std::to_string(s.left.score) + "-" + std::to_string(s.right.score)});
    }
    left = s.left.score;
    right = s.right.score;
  }
  std::stable_sort(marks.begin(), marks.end(),
                   [](const TimelineMark& a, const TimelineMark& b) { return a.show_index < b.show_index; });
  return marks;
}

}  // namespace fieldlens::view
