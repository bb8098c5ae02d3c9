// Shots found in the real corpus games: every goal is a shot with outcome goal, and a
// stretch of corpus01 matches a hand-made list of its kicks and shots.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "model/shots.h"
#include "monitor/log_summary.h"
#include "monitor/rcg_reader.h"
#include "monitor/shot_reading.h"

namespace model {
namespace {

std::string corpus(int n) {
  char name[64];
  std::snprintf(name, sizeof name, "/corpus/corpus%02d_v6.rcg.gz", n);
  return std::string(FIELDLENS_FIXTURES_DIR) + name;
}

TEST(CorpusShots, EveryGoalIsAShotWithOutcomeGoal) {
  int goals = 0, goal_shots = 0;
  for (int n = 1; n <= 8; ++n) {
    const std::string path = corpus(n);
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "corpus fixture missing: " << path;
    const monitor::LoadResult loaded = monitor::load_rcg_file(path);
    ASSERT_FALSE(loaded.error) << path;
    const monitor::Timeline& t = *loaded.timeline;
    const monitor::GameShots found = monitor::read_shots(t, ModelParams{});
    // Every goal_X play mode change, and the shot that ends at it.
    for (const monitor::PlayModeChange& c : t.play_mode_changes()) {
      if (c.mode != PlayMode::AfterGoal_Left && c.mode != PlayMode::AfterGoal_Right) continue;
      ++goals;
      const Side side = c.mode == PlayMode::AfterGoal_Left ? Side::Left : Side::Right;
      int matched = 0;
      for (const Shot& s : found.shots)
        if (s.outcome == ShotOutcome::Goal && s.kick.kicker.side == side && s.outcome_cycle == c.cycle) ++matched;
      EXPECT_EQ(matched, 1) << path << ": goal_" << side_char(side) << " at cycle " << c.cycle;
      goal_shots += matched;
    }
  }
  // The fixtures README's results (5-2, 4-5, 1-3, 3-3, 1-6, 2-1, 0-3, 4-0) add up to 43.
  EXPECT_EQ(goals, 43);
  EXPECT_EQ(goal_shots, goals);
}

// The kicks and shots of two stretches of corpus01, made by hand: the shows of cycles
// 1905-1929 and 2820-2841 were printed (ball position and velocity, every player within
// 1.2 m of the ball or with a kick/catch/tackle bit, from the raw show lines with a short
// script) and read one by one. Kicks: each K bit once per cycle (not l11's at 1914: its state
// 0x7 has the kick-fault bit too), r3's tackle (T) at the foul of 1914 once; no velocity jumps without a bit. Shots, worked out from each kick's
// ball position and velocity (course to x = 52.5, |y| <= 7.01 + 1, within |v| / 0.06 m):
// 1916 l7 (crosses at y = -2.6; l9 touches it at 1918: blocked), 1924 l9 (y = -4.4, but
// l9's own kick at 1925 makes it a dribble), 1925 l9 (y = -1.6, goal_l at 1928) and
// 2828 l11 (y = -4.5, goal_l at 2840).
TEST(CorpusShots, StretchOfCorpus01MatchesTheHandMadeList) {
  const std::string path = corpus(1);
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "corpus fixture missing: " << path;
  const monitor::LoadResult loaded = monitor::load_rcg_file(path);
  ASSERT_FALSE(loaded.error);
  const monitor::GameShots found = monitor::read_shots(*loaded.timeline, ModelParams{});
  const auto in_stretch = [](int cycle) { return (cycle >= 1905 && cycle <= 1929) || (cycle >= 2820 && cycle <= 2841); };
  std::vector<std::string> kicks, shots;
  for (const Kick& k : found.kicks)
    if (in_stretch(k.cycle))
      kicks.push_back(std::to_string(k.cycle) + " " + side_char(k.kicker.side) + std::to_string(k.kicker.unum) +
                      (k.by_velocity ? " v" : ""));
  for (const Shot& s : found.shots)
    if (in_stretch(s.kick.cycle))
      shots.push_back(std::to_string(s.kick.cycle) + " " + side_char(s.kick.kicker.side) +
                      std::to_string(s.kick.kicker.unum) + " " + std::string(outcome_name(s.outcome)) + " " +
                      std::to_string(s.outcome_cycle));
  const std::vector<std::string> want_kicks = {"1907 l11", "1908 l11", "1909 l11", "1914 r3",
                                               "1916 l7",  "1918 l9",  "1920 l9",  "1921 l9",  "1922 l9",
                                               "1924 l9",  "1925 l9",  "2822 l11", "2823 l11", "2824 l11",
                                               "2828 l11"};
  const std::vector<std::string> want_shots = {"1916 l7 blocked 1918", "1925 l9 goal 1928", "2828 l11 goal 2840"};
  EXPECT_EQ(kicks, want_kicks);
  EXPECT_EQ(shots, want_shots);
  for (const Shot& s : found.shots) {
    if (s.kick.cycle != 2828) continue;
    // l11 at the kick's show, his numbers by the model's own functions' conventions.
    EXPECT_NEAR(s.goal_line_m, 52.5 - s.position.x(), 1e-9);
    EXPECT_NEAR(s.eval.d, s.goal_line_m, 1e-9);  // d_unit 1
    EXPECT_GT(s.eval.alpha, 0.2);
    EXPECT_TRUE(s.goalie.present);
    EXPECT_LE(s.goalie.open_angle, s.eval.alpha);
  }
}

TEST(ShotGeometry, GoalLineCrossingAndOpenAngleByHand) {
  // From (42.5, 0) at (1, 0.5) m/cycle: the line x = 52.5 at y = 5, 11.18 m away; the ball
  // rolls |v| / 0.06 = 18.6 m.
  const auto c = goal_line_crossing(Ball{Vec2(42.5, 0), Vec2(1, 0.5)}, 52.5, 8.01, 0.94);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->y(), 5.0, 1e-12);
  EXPECT_FALSE(goal_line_crossing(Ball{Vec2(42.5, 0), Vec2(1, 0.5)}, 52.5, 4.0, 0.94));    // wide
  EXPECT_FALSE(goal_line_crossing(Ball{Vec2(42.5, 0), Vec2(0.5, 0.25)}, 52.5, 8.01, 0.94));  // 9.3 m: short
  EXPECT_FALSE(goal_line_crossing(Ball{Vec2(42.5, 0), Vec2(-1, 0)}, 52.5, 8.01, 0.94));     // away
  // alpha from (42.5, 0) = 2 atan(7.01 / 10) = 1.222794; a goalie 9 m away on the axis with
  // 1.2 m reach covers 2 asin(1.2 / 9) = 0.267463.
  const GoalPosts posts{Vec2(52.5, -7.01), Vec2(52.5, 7.01)};
  EXPECT_NEAR(open_angle(Vec2(42.5, 0), Vec2(51.5, 0), 1.2, posts), 1.222794 - 0.267463, 1e-5);
  EXPECT_NEAR(open_angle(Vec2(42.5, 0), Vec2(42.5, 20), 1.2, posts), 1.222794, 1e-5);  // off to the side
  EXPECT_EQ(open_angle(Vec2(42.5, 0), Vec2(43, 0), 1.2, posts), 0.0);                   // on the ball
}

}  // namespace
}  // namespace model
