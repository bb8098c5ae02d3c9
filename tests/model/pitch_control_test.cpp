// The reach-time model (docs/pitch-control.md) against values worked out by hand from its
// formulas, and the dominance / pitch control grids built on it.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "model/pitch_control.h"
#include "model/reach_time.h"

namespace model {
namespace {

// Default type: accel 0.006 * 1 * 100 = 0.6, run speed min(1.05, 0.6 / 0.6) = 1.0, reach 1.085.
Player at_rest(Vec2 position, double body_deg = 0, Side side = Side::Left, int unum = 1) {
  Player p;
  p.side = side;
  p.unum = unum;
  p.state = player_state::kStand;
  p.position = position;
  p.body_deg = body_deg;
  return p;
}

TEST(ReachTime, DerivesTheRunnerFromTheType) {
  const Runner r = runner_of(at_rest({0, 0}), default_player_type());
  EXPECT_DOUBLE_EQ(r.accel, 0.6);
  EXPECT_DOUBLE_EQ(r.run_speed, 1.0);
  EXPECT_DOUBLE_EQ(r.reach, 1.085);
  EXPECT_DOUBLE_EQ(r.turn_rate, 180.0);
  PlayerType fast;
  fast.player_speed_max = 0.9;  // caps a terminal speed of 0.63 / 0.55 = 1.145
  fast.dash_power_rate = 0.007;
  fast.effort_max = 0.9;
  fast.player_decay = 0.45;
  fast.kickable_margin = 0.8;
  Player moving = at_rest({0, 0});
  moving.velocity = {0.3, 0.4};  // |v| = 0.5: turn rate 180 / (1 + 5 * 0.5)
  const Runner h = runner_of(moving, fast);
  EXPECT_NEAR(h.accel, 0.63, 1e-12);
  EXPECT_DOUBLE_EQ(h.run_speed, 0.9);
  EXPECT_NEAR(h.reach, 1.185, 1e-12);
  EXPECT_NEAR(h.turn_rate, 180.0 / 3.5, 1e-12);
}

TEST(ReachTime, AcceleratesThenRunsStraightAhead) {
  const Runner r = runner_of(at_rest({0, 0}), default_player_type());
  // 10 m past the reach: 1/0.6 cycles to reach 1 m/cycle over 0.8333 m, then 9.1667 m at 1.
  EXPECT_NEAR(reach_time(r, {11.085, 0}), 10.833333333333333, 1e-9);
  // 0.3 m: still accelerating, sqrt(2 * 0.6 * 0.3) / 0.6 = 1 cycle.
  EXPECT_NEAR(reach_time(r, {1.385, 0}), 1.0, 1e-9);
  EXPECT_EQ(reach_time(r, {1.0, 0.3}), 0.0);  // within the reach already
}

TEST(ReachTime, TurnsOnlyByWhatTheBodyLineMisses) {
  const Runner r = runner_of(at_rest({0, 0}, 0), default_player_type());
  // 90 degrees off, asin(1.085 / 11.085) = 5.6171 of them free: 84.383 / 180 cycles of turn.
  const ReachTime t = reach_time_parts(r, {0, 11.085});
  EXPECT_NEAR(t.turn, 0.46879385827317155, 1e-9);
  EXPECT_NEAR(t.run, 10.833333333333333, 1e-9);
  // Near, the reach covers most of the angle: asin(1.085 / 1.2) = 64.71 degrees free.
  EXPECT_NEAR(reach_time_parts(r, {0, 1.2}).turn, (90 - 64.71127989844086) / 180, 1e-9);
  EXPECT_EQ(reach_time_parts(r, {3, 0.5}).turn, 0.0);  // 9.46 degrees off, 20.90 free
}

TEST(ReachTime, KeepsTheVelocityAlongTheWayAndLosesItOverTheTurn) {
  Player p = at_rest({0, 0}, 0);
  p.velocity = {0.5, 0};
  const Runner r = runner_of(p, default_player_type());
  // From 0.5 m/cycle: 0.8333 cycles over 0.625 m to 1 m/cycle, then 9.375 m.
  EXPECT_NEAR(reach_time(r, {11.085, 0}), 10.208333333333334, 1e-9);
  // Behind him: 174.38 degrees at 180 / 3.5 per cycle, and nothing of the velocity helps.
  const ReachTime back = reach_time_parts(r, {-11.085, 0});
  EXPECT_NEAR(back.turn, 3.3907785039561005, 1e-9);
  EXPECT_NEAR(back.run, 10.833333333333333, 1e-9);
  // Running at 0.4 across his body (body 90): the turn (at 60 deg/cycle) decays the speed by 0.4^turn.
  Player across = at_rest({0, 0}, 90);
  across.velocity = {0.4, 0};
  EXPECT_NEAR(reach_time(runner_of(across, default_player_type()), {11.085, 0}), 12.066084377598036, 1e-9);
}

TEST(ReachTime, UsesTheHeterogeneousType) {
  PlayerType t;
  t.player_speed_max = 0.9;
  t.dash_power_rate = 0.007;
  t.effort_max = 0.9;
  t.player_decay = 0.45;
  t.kickable_margin = 0.8;
  Player p = at_rest({0, 0});
  p.type_id = 3;
  t.id = 3;
  const PlayerTypes types = {default_player_type(), default_player_type(), default_player_type(), t};
  // accel 0.63, run speed 0.9: 20 m past the reach in 0.9/0.63 + (20 - 0.6429) / 0.9.
  EXPECT_NEAR(reach_time(runner_of(p, types), {21.185, 0}), 22.936507936507937, 1e-9);
  p.type_id = 17;  // unknown: the default type
  EXPECT_NEAR(reach_time(runner_of(p, types), {11.085, 0}), 10.833333333333333, 1e-9);
}

WorldState two_players(Vec2 left, Vec2 right) {
  WorldState w;
  w.play_mode = PlayMode::PlayOn;
  for (Player& p : w.players) p.state = 0;
  w.player(Side::Left, 1) = at_rest(left, 0, Side::Left, 1);
  w.player(Side::Right, 1) = at_rest(right, 180, Side::Right, 1);
  return w;
}

TEST(PitchControl, MarginAndProbabilityFollowTheArrivalTimes) {
  const auto runners = side_runners(two_players({-10, 0}, {10, 0}), {});
  ASSERT_EQ(runners.size(), 2u);
  const Arrival mid = arrival_at(runners, {0, 0});
  EXPECT_NEAR(mid.margin(), 0.0, 1e-12);
  EXPECT_NEAR(control_probability(mid, Side::Left), 0.5, 1e-12);
  // At (-5, 0) the left player runs 3.915 m, the right one 13.915 m: 10 cycles apart.
  const Arrival near_left = arrival_at(runners, {-5, 0});
  EXPECT_EQ(near_left.first, 0);
  EXPECT_NEAR(near_left.margin(), 10.0, 1e-9);
  EXPECT_NEAR(control_probability(near_left, Side::Left), 1 / (1 + std::exp(-10 / kPitchControlScale)), 1e-12);
  EXPECT_NEAR(control_probability(near_left, Side::Right), 1 - control_probability(near_left, Side::Left), 1e-12);
  EXPECT_NEAR(kPitchControlScale, 2.480980029398064, 1e-12);
}

TEST(PitchControl, ASideWithNobodyOnThePitchNeverArrives) {
  WorldState w = two_players({-10, 0}, {10, 0});
  w.player(Side::Right, 1).state = 0;
  const auto runners = side_runners(w, {});
  const Arrival a = arrival_at(runners, {40, 20});
  EXPECT_EQ(a.right, kNeverCycles);
  EXPECT_NEAR(control_probability(a, Side::Left), 1.0, 1e-12);
  EXPECT_EQ(arrival_at({}, {0, 0}).first, -1);
}

TEST(PitchControl, GridsUseTheHeatmapsTexelCentres) {
  FieldGeometry field;
  const auto runners = side_runners(two_players({-10, 0}, {10, 0}), {});
  const FieldGrid g = dominance_grid(runners, field, 0.5);
  ASSERT_EQ(g.width, 210);
  ASSERT_EQ(g.height, 136);
  EXPECT_NEAR(g.centre(0, 0, field).x(), -52.25, 1e-12);
  EXPECT_NEAR(g.centre(0, 0, field).y(), -33.75, 1e-12);
  // Left of the centre line the left player is first, right of it the right one.
  EXPECT_GT(g.values[68 * 210 + 10], 0);
  EXPECT_LT(g.values[68 * 210 + 200], 0);
  const FieldGrid p = pitch_control_grid(runners, field, 0.5, Side::Right);
  EXPECT_NEAR(p.values[68 * 210 + 10], control_probability(arrival_at(runners, g.centre(10, 68, field)), Side::Right),
              1e-15);
}

TEST(PitchControl, ControlledAreasAddUpToThePitch) {
  FieldGeometry field;
  const auto runners = side_runners(two_players({-10, 0}, {10, 0}), {});
  const std::vector<double> areas = controlled_areas(runners, field, 0.5);
  ASSERT_EQ(areas.size(), 2u);
  EXPECT_NEAR(areas[0] + areas[1], 105.0 * 68.0, 1e-6);
  EXPECT_NEAR(areas[0], areas[1], 1e-6);  // mirror images: each holds his half
}

}  // namespace
}  // namespace model
