// The everyday tools' view logic: reverse playback and the loop, without pixels.
#include <gtest/gtest.h>

#include "app/view/playback.h"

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

}  // namespace
}  // namespace fieldlens::view
