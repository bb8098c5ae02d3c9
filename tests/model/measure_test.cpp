// The measuring tool's numbers, each against a value worked out by hand from the server's
// motion rules (move by the speed, then decay it).
#include <gtest/gtest.h>

#include "model/measure.h"

namespace model {
namespace {

TEST(Measure, DirectionIsTheServersAngleWithYDown) {
  EXPECT_DOUBLE_EQ(direction_deg({0, 0}, {1, 1}), 45);     // down-right on screen
  EXPECT_DOUBLE_EQ(direction_deg({0, 0}, {0, -2}), -90);   // up
  EXPECT_DOUBLE_EQ(direction_deg({3, 4}, {-1, 4}), 180);
  EXPECT_DOUBLE_EQ(direction_deg({3, 4}, {3, 4}), 0);
}

TEST(Measure, BallCyclesAtFullSpeed) {
  // 3 m/cycle, decay 0.94: after 1..4 cycles 3, 5.82, 8.4708, 10.962552 m.
  EXPECT_EQ(ball_cycles_to_travel(3, 3, 0.94), 1);
  EXPECT_EQ(ball_cycles_to_travel(8.47, 3, 0.94), 3);
  EXPECT_EQ(ball_cycles_to_travel(10, 3, 0.94), 4);
  EXPECT_EQ(ball_cycles_to_travel(0, 3, 0.94), 0);
  // It never rolls 3 / 0.06 = 50 m.
  EXPECT_FALSE(ball_cycles_to_travel(50, 3, 0.94));
  EXPECT_FALSE(ball_cycles_to_travel(60, 3, 0.94));
  EXPECT_FALSE(ball_cycles_to_travel(10, 0, 0.94));
  EXPECT_FALSE(ball_cycles_to_travel(10, 3, 1.0));
}

TEST(Measure, FirstSpeedThatStopsThere) {
  EXPECT_NEAR(ball_first_speed_to_stop(10, 0.94), 0.6, 1e-12);  // 0.6 / 0.06 = 10 m
  EXPECT_DOUBLE_EQ(ball_first_speed_to_stop(-1, 0.94), 0);
}

TEST(Measure, PlayerCyclesFromStanding) {
  const MotionParams params;  // maxpower 100
  PlayerType type;            // dash_power_rate 0.006, effort 1: accel 0.6; decay 0.4; max 1.05
  // Speeds 0.6, 0.84, 0.936: 0.6, 1.44, 2.376 m after 1..3 cycles.
  EXPECT_EQ(player_cycles_to_run(0.6, type, params), 1);
  EXPECT_EQ(player_cycles_to_run(1.44, type, params), 2);
  EXPECT_EQ(player_cycles_to_run(2, type, params), 3);
  EXPECT_EQ(player_cycles_to_run(0, type, params), 0);
  // Capped at 0.7 m/cycle: 0.6, then 0.7 each cycle (0.84 capped): 0.6, 1.3, 2.0 m.
  type.player_speed_max = 0.7;
  EXPECT_EQ(player_cycles_to_run(1.95, type, params), 3);
  EXPECT_EQ(player_cycles_to_run(2.6, type, params), 4);
  type.dash_power_rate = 0;
  EXPECT_FALSE(player_cycles_to_run(1, type, params));
  type = PlayerType{};
  EXPECT_FALSE(player_cycles_to_run(1000, type, params, 100));  // ~1 m/cycle: not in 100
}

TEST(Measure, ParamsFromServerParamWithDefaults) {
  ParamSet server;
  server.values = {{"ball_speed_max", 2.5}, {"ball_decay", 0.9}};
  const MotionParams p = motion_params_from(server);
  EXPECT_DOUBLE_EQ(p.ball_speed_max, 2.5);
  EXPECT_DOUBLE_EQ(p.ball_decay, 0.9);
  EXPECT_DOUBLE_EQ(p.max_power, 100);
  EXPECT_EQ(motion_params_from({}), MotionParams{});
}

}  // namespace
}  // namespace model
