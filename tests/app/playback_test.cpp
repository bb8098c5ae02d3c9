#include <gtest/gtest.h>

#include "app/view/picking.h"
#include "app/view/playback.h"
#include "scene.h"

namespace fieldlens::view {
namespace {

TEST(Playback, AdvancesTenShowsASecondTimesTheSpeed) {
  ViewState v;
  v.playing = true;
  EXPECT_TRUE(advance_playback(v, 0.5, 100));
  EXPECT_EQ(v.current, 5u);
  change_speed(v, +2);  // 4x
  EXPECT_DOUBLE_EQ(v.speed(), 4.0);
  advance_playback(v, 0.25, 100);
  EXPECT_EQ(v.current, 15u);
  // Fractions accumulate instead of being lost.
  change_speed(v, -4);  // 0.25x: 2.5 shows a second
  for (int i = 0; i < 4; ++i) advance_playback(v, 0.1, 100);
  EXPECT_EQ(v.current, 16u);
}

TEST(Playback, TheWindowSleepsExactlyUntilTheNextShowIsDue) {
  ViewState view;
  EXPECT_FALSE(seconds_to_next_show(view));  // paused: no timer
  view.playing = true;
  EXPECT_DOUBLE_EQ(*seconds_to_next_show(view), 0.1);  // 1x: 10 shows a second
  // Sleeping that long (plus a late wake-up) advances exactly one show and leaves the rest.
  EXPECT_TRUE(advance_playback(view, *seconds_to_next_show(view) + 0.003, 100));
  EXPECT_EQ(view.current, 1u);
  EXPECT_NEAR(*seconds_to_next_show(view), 0.097, 1e-9);
  change_speed(view, +2);  // 4x
  EXPECT_NEAR(*seconds_to_next_show(view), 0.097 / 4, 1e-9);
}

TEST(Playback, StopsAtTheEndAndNotWhenPaused) {
  ViewState v;
  EXPECT_FALSE(advance_playback(v, 10, 100));
  EXPECT_EQ(v.current, 0u);
  v.playing = true;
  advance_playback(v, 100, 100);
  EXPECT_EQ(v.current, 99u);
  EXPECT_FALSE(v.playing);
}

TEST(Playback, SpeedIsClampedToQuarterAndSixteen) {
  ViewState v;
  change_speed(v, -10);
  EXPECT_DOUBLE_EQ(v.speed(), 0.25);
  change_speed(v, +10);
  EXPECT_DOUBLE_EQ(v.speed(), 16.0);
}

TEST(Playback, StepAndSeekClampAndLeaveLiveFollow) {
  ViewState v;
  v.playing = true;
  step(v, -5, 50);
  EXPECT_EQ(v.current, 0u);
  EXPECT_FALSE(v.playing);
  EXPECT_FALSE(v.follow_live);
  step(v, 1000, 50);
  EXPECT_EQ(v.current, 49u);
  EXPECT_TRUE(v.follow_live);  // at the newest show again
  seek(v, 7, 50);
  EXPECT_EQ(v.current, 7u);
  seek(v, 3, 0);
  EXPECT_EQ(v.current, 0u);
}

TEST(Playback, ScrubberMapsEndsAndRoundTrips) {
  EXPECT_EQ(scrub_index(100, 100, 500, 251), 0u);
  EXPECT_EQ(scrub_index(600, 100, 500, 251), 250u);
  EXPECT_EQ(scrub_index(-50, 100, 500, 251), 0u);
  EXPECT_EQ(scrub_index(9999, 100, 500, 251), 250u);
  EXPECT_EQ(scrub_index(350, 100, 500, 251), 125u);
  for (std::size_t i = 0; i < 251; i += 13) EXPECT_EQ(scrub_index(scrub_x(i, 100, 500, 251), 100, 500, 251), i);
  EXPECT_EQ(scrub_index(300, 100, 500, 1), 0u);
}

TEST(Playback, GoalJumpsSkipPlayModeMarks) {
  const std::vector<TimelineMark> marks = {{TimelineMark::Kind::PlayMode, 5, 5, "kick_off_l"},
                                           {TimelineMark::Kind::Goal, 40, 40, "goal 0-1"},
                                           {TimelineMark::Kind::PlayMode, 60, 60, "play_on"},
                                           {TimelineMark::Kind::Goal, 90, 90, "goal 1-1"}};
  EXPECT_EQ(next_goal(marks, 0), 40u);
  EXPECT_EQ(next_goal(marks, 40), 90u);
  EXPECT_FALSE(next_goal(marks, 90));
  EXPECT_EQ(previous_goal(marks, 90), 40u);
  EXPECT_EQ(previous_goal(marks, 100), 90u);
  EXPECT_FALSE(previous_goal(marks, 40));
}

TEST(Playback, GameClockIsTenCyclesASecond) {
  EXPECT_EQ(game_clock(0), "00:00");
  EXPECT_EQ(game_clock(1138), "01:53");
  EXPECT_EQ(game_clock(6000), "10:00");
}

TEST(Picking, ClickSelectsTheNearestPlayerUnderTheCursor) {
  const model::WorldState w = testing::attack_scene();
  const Viewport vp{{0, 0}, {1150, 780}};
  const FieldTransform t(vp, model::FieldGeometry{}, FieldCamera{});
  const model::Vec2 at_l9 = t.to_screen(w.player(model::Side::Left, 9).position);
  EXPECT_EQ(pick_player(w, t, at_l9 + model::Vec2(3, -2), 12), (model::PlayerRef{model::Side::Left, 9}));
  const model::Vec2 at_r1 = t.to_screen(w.player(model::Side::Right, 1).position);
  EXPECT_EQ(pick_player(w, t, at_r1, 12), (model::PlayerRef{model::Side::Right, 1}));
  // Far from everyone: nothing.
  EXPECT_FALSE(pick_player(w, t, t.to_screen({0, 33}), 12));
  // Between two players, the nearer one wins.
  model::WorldState two = w;
  two.player(model::Side::Right, 5).position = w.player(model::Side::Left, 9).position + model::Vec2(1.0, 0);
  const model::Vec2 nearer_r5 = t.to_screen(w.player(model::Side::Left, 9).position + model::Vec2(0.7, 0));
  EXPECT_EQ(pick_player(two, t, nearer_r5, 12), (model::PlayerRef{model::Side::Right, 5}));
}

TEST(Picking, OffPitchSlotsAreNeverPicked) {
  model::WorldState w = testing::attack_scene();
  w.player(model::Side::Left, 9).state = 0;
  const FieldTransform t(Viewport{}, model::FieldGeometry{}, FieldCamera{});
  const auto picked = pick_player(w, t, t.to_screen(w.player(model::Side::Left, 9).position), 3);
  EXPECT_FALSE(picked && *picked == (model::PlayerRef{model::Side::Left, 9}));
  EXPECT_EQ(nearest_to_ball(testing::attack_scene()), (model::PlayerRef{model::Side::Left, 9}));
  EXPECT_EQ(nearest_to_ball(testing::attack_scene(), model::Side::Right)->side, model::Side::Right);
}

}  // namespace
}  // namespace fieldlens::view
