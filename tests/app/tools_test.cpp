// The everyday tools' view logic: reverse playback and the loop, the measuring tool's
// readout and the trails' points, without pixels.
#include <gtest/gtest.h>

#include "app/view/measure_tool.h"
#include "app/view/playback.h"
#include "app/view/trails.h"
#include "scene.h"

namespace fieldlens::view {
namespace {

TEST(ReversePlayback, GoesBackAtEverySpeedAndStopsAtTheFirstShow) {
  for (int step = 0; step < static_cast<int>(kSpeeds.size()); ++step) {
    ViewState v;
    v.speed_step = step;
    v.current = 500;
    v.playing = true;
    v.reverse = true;
    advance_playback(v, 1.0, 1000);  // one second: 10 shows times the speed
    EXPECT_EQ(v.current, 500u - static_cast<std::size_t>(10 * kSpeeds[static_cast<std::size_t>(step)]))
        << kSpeeds[static_cast<std::size_t>(step)] << "x";
    EXPECT_TRUE(v.playing);
  }
  ViewState v;
  v.current = 3;
  v.playing = v.reverse = true;
  EXPECT_TRUE(advance_playback(v, 1.0, 100));
  EXPECT_EQ(v.current, 0u);
  EXPECT_FALSE(v.playing);
}

TEST(LoopPlayback, WrapsInsideTheRangeBothWays) {
  ViewState v;
  v.loop = LoopRange{10, 14};  // 5 shows
  v.current = 13;
  v.playing = true;
  advance_playback(v, 0.3, 100);  // 3 shows: 14, 10, 11
  EXPECT_EQ(v.current, 11u);
  EXPECT_TRUE(v.playing);
  v.reverse = true;
  advance_playback(v, 0.2, 100);  // 10, 14
  EXPECT_EQ(v.current, 14u);
  advance_playback(v, 10.0, 100);  // 100 shows back: a whole number of laps
  EXPECT_EQ(v.current, 14u);
  // From outside the range, playing enters it at the end it starts from.
  v.current = 50;
  advance_playback(v, 0.1, 100);
  EXPECT_EQ(v.current, 14u);
  v.reverse = false;
  v.current = 2;
  advance_playback(v, 0.1, 100);
  EXPECT_EQ(v.current, 10u);
  // A loop past the end of a shorter source is cut to it, or ignored.
  EXPECT_EQ(clamped_loop(LoopRange{10, 14}, 12), (LoopRange{10, 11}));
  EXPECT_FALSE(clamped_loop(LoopRange{10, 14}, 10));
  EXPECT_FALSE(clamped_loop(std::nullopt, 10));
}

TEST(LoopPlayback, SetFromTheKeysAndTheTimeline) {
  // [ at 20 with no loop: 20 to the last show; ] at 30: 20..30; [ at 40 pushes the end along.
  LoopRange loop = loop_with_end(std::nullopt, 20, false, 100);
  EXPECT_EQ(loop, (LoopRange{20, 99}));
  loop = loop_with_end(loop, 30, true, 100);
  EXPECT_EQ(loop, (LoopRange{20, 30}));
  EXPECT_EQ(loop_with_end(loop, 40, false, 100), (LoopRange{40, 40}));
  EXPECT_EQ(loop_with_end(std::nullopt, 5, true, 100), (LoopRange{0, 5}));
  EXPECT_EQ(loop_with_end(std::nullopt, 500, true, 100), (LoopRange{0, 99}));
  // Shift+click: from the current show without a loop; then the nearer end moves.
  loop = loop_with_nearer_end(std::nullopt, 50, 20);
  EXPECT_EQ(loop, (LoopRange{20, 50}));
  EXPECT_EQ(loop_with_nearer_end(loop, 0, 45), (LoopRange{20, 45}));
  EXPECT_EQ(loop_with_nearer_end(loop, 0, 25), (LoopRange{25, 50}));
  EXPECT_EQ(loop_with_nearer_end(loop, 0, 10), (LoopRange{10, 50}));
}

TEST(MeasureTool, ReadoutOfTheLineAndTheSelectedPlayer) {
  const model::WorldState world = testing::attack_scene();  // l9 at (38, 4), type 0 (9 % 3)
  const model::PlayerTypes types = testing::three_types();
  const MeasureLine line{{30, 4}, {40, 4}};                 // 10 m straight right
  const MeasureReadout r = measure(line, model::MotionParams{}, world, types, model::PlayerRef{model::Side::Left, 9});
  EXPECT_DOUBLE_EQ(r.distance, 10);
  EXPECT_DOUBLE_EQ(r.direction_deg, 0);
  EXPECT_EQ(r.ball_cycles, 4);  // 3, 5.82, 8.47, 10.96 m
  EXPECT_NEAR(r.first_speed, 0.6, 1e-12);
  ASSERT_TRUE(r.player);
  EXPECT_DOUBLE_EQ(r.player_distance, 2);  // from (38, 4) to (40, 4)
  EXPECT_EQ(r.player_cycles, 3);           // 0.6, 1.44, 2.376 m with the default dash
  EXPECT_EQ(measure_text(r), (std::vector<std::string>{"10.00 m, 0.0 deg", "ball: 4 cycles at 3.00",
                                                       "first speed to stop there: 0.600",
                                                       "l9 (type 0): 3 cycles to run 2.00 m"}));
  // Nobody selected, and out of the ball's reach: no player line, and it says so.
  const MeasureReadout far = measure({{-50, 0}, {50, 0}}, model::MotionParams{}, world, types, std::nullopt);
  EXPECT_FALSE(far.player);
  EXPECT_FALSE(far.ball_cycles);
  const auto text = measure_text(far);
  ASSERT_EQ(text.size(), 3u);
  EXPECT_EQ(text[1], "ball: out of reach at 3.00");
  EXPECT_EQ(text[2], "first speed to stop there: 6.000 (over ball_speed_max)");
}

TEST(Trails, TheLastCyclesOfTheBallAndTheSelectedPlayerOldestFirst) {
  std::vector<model::WorldState> worlds;
  for (int i = 0; i < 20; ++i) {
    model::WorldState w = testing::attack_scene(i < 11 ? 100 + i : 99 + i);  // a stoppage repeats cycle 110
    w.ball.position = {static_cast<double>(i), 0};
    w.player(model::Side::Left, 9).position = {0, static_cast<double>(i)};
    if (i == 8) w.player(model::Side::Left, 9).state = 0;  // off the pitch in that show
    worlds.push_back(w);
  }
  const WorldListSource source(worlds);
  const Trails t = trails(source, 12, 4, model::PlayerRef{model::Side::Left, 9});
  // Cycle 111 at index 12: cycles 107..111 are indices 7..12 (110 twice).
  ASSERT_EQ(t.ball.size(), 6u);
  EXPECT_EQ(t.ball.front(), model::Vec2(7, 0));
  EXPECT_EQ(t.ball.back(), model::Vec2(12, 0));
  EXPECT_EQ(t.player.size(), 5u);  // not index 8
  EXPECT_EQ(t.player[1], model::Vec2(0, 9));
  EXPECT_TRUE(trails(source, 12, 4, std::nullopt).player.empty());
  EXPECT_EQ(trails(source, 0, 50, std::nullopt).ball.size(), 1u);
  EXPECT_TRUE(trails(WorldListSource({}), 0, 50, std::nullopt).ball.empty());
}

}  // namespace
}  // namespace fieldlens::view
