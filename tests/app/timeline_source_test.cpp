// The views over a loaded log: marks, scrubbing to the right show.
#include <gtest/gtest.h>

#include "app/view/game_loading.h"
#include "app/view/playback.h"
#include "app/view/timeline_source.h"

namespace fieldlens::view {
namespace {

TEST(TimelineSource, SampleHasTheGoalMarkedAndScrubbingLandsOnTheRightShow) {
  const monitor::LoadResult sample = load_sample();
  ASSERT_FALSE(sample.error) << sample.error->message;
  const TimelineSource source(sample.timeline);
  ASSERT_GT(source.size(), 200u);
  EXPECT_EQ(source.cycle(0), 1000);
  const auto marks = source.marks();
  const auto goal = next_goal(marks, 0);
  ASSERT_TRUE(goal);
  EXPECT_EQ(source.cycle(*goal), 1138);
  EXPECT_EQ(source.world(*goal).team(model::Side::Right).score, 1);
  // Scrubbing at the goal mark's x lands on the goal's show.
  const double x = scrub_x(*goal, 40, 1200, source.size());
  EXPECT_EQ(scrub_index(x, 40, 1200, source.size()), *goal);
  // The middle of the bar is the middle show, and its cycle is the timeline's.
  const std::size_t mid = scrub_index(640, 40, 1200, source.size());
  EXPECT_EQ(mid, (source.size() - 1 + 1) / 2);
  EXPECT_EQ(source.cycle(mid), sample.timeline->key(mid).cycle);
  EXPECT_EQ(source.world(mid).cycle, source.cycle(mid));
}

}  // namespace
}  // namespace fieldlens::view
