// Timeline marks from a hand-built monitor::Timeline (no log needed).
#include <gtest/gtest.h>

#include "app/view/timeline_source.h"
#include "scene.h"

namespace fieldlens::view {
namespace {

model::Team team(const char* name, int score) {
  model::Team t;
  t.name = name;
  t.score = score;
  return t;
}

TEST(TimelineMarks, GoalsAreScoreIncreasesAndPlayModesAreKept) {
  monitor::Timeline timeline;
  timeline.note_play_mode(1, model::PlayMode::KickOff_Left);
  timeline.note_teams(1, team("A", 0), team("B", 0));
  for (int c = 1; c <= 30; ++c) {
    if (c == 5) timeline.note_play_mode(5, model::PlayMode::PlayOn);
    if (c == 20) {
      timeline.note_play_mode(20, model::PlayMode::AfterGoal_Right);
      timeline.note_teams(20, team("A", 0), team("B", 1));
    }
    if (c == 25) timeline.note_teams(25, team("A", 0), team("B", 1));  // same score: no goal
    model::WorldState w = testing::attack_scene(c);
    w.play_mode = c < 5 ? model::PlayMode::KickOff_Left : c < 20 ? model::PlayMode::PlayOn : model::PlayMode::AfterGoal_Right;
    w.team(model::Side::Left) = team("A", 0);
    w.team(model::Side::Right) = team("B", c >= 20 ? 1 : 0);
    timeline.append_show(w);
  }
  const std::vector<TimelineMark> marks = timeline_marks(timeline);
  int goals = 0;
  std::size_t goal_index = 0;
  bool saw_play_on = false;
  for (const TimelineMark& m : marks) {
    if (m.kind == TimelineMark::Kind::Goal) {
      ++goals;
      goal_index = m.show_index;
      EXPECT_EQ(m.label, "goal 0-1");
    }
    if (m.kind == TimelineMark::Kind::PlayMode && m.label == "play_on") saw_play_on = true;
  }
  EXPECT_EQ(goals, 1);
  EXPECT_EQ(timeline.key(goal_index).cycle, 20);
  EXPECT_TRUE(saw_play_on);
  for (std::size_t i = 1; i < marks.size(); ++i) EXPECT_LE(marks[i - 1].show_index, marks[i].show_index);
}

}  // namespace
}  // namespace fieldlens::view
