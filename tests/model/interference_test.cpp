// xi on hand-built scenes, and the grid against the scalar oracle.
#include <gtest/gtest.h>

#include <random>

#include "model/evaluation.h"
#include "model/interference.h"
#include "model/shooting_grid.h"

namespace model {
namespace {

const FieldGeometry kPitch;
const GoalPosts kPosts = goal_posts(kPitch, 52.5);

TEST(Interference, CountsOpponentsInsideTheShotTriangle) {
  const ModelParams params;
  const Vec2 shooter(40, 0);
  const std::vector<Vec2> opponents = {
      {50, 0},    // in the triangle
      {45, 2},    // in the triangle (it spans y in +-2.8 at x = 45)
      {45, 3},    // just outside it
      {45, 20},   // outside, far
      {30, 0},    // behind the shooter, far
      {52.6, 0},  // behind the goal line
  };
  const Interference i = interference(shooter, kPosts, opponents, params);
  EXPECT_EQ(i.in_triangle, 2);
  EXPECT_EQ(i.pressing, 0);
  EXPECT_EQ(i.xi(), 2);
}

TEST(Interference, PressRadiusCountsOtherOpponentsOnce) {
  ModelParams params;
  const Vec2 shooter(40, 0);
  const std::vector<Vec2> opponents = {
      {41, 0},      // in the triangle and within 2 m: counted once, as in the triangle
      {39, 1},      // behind, within 2 m: pressing
      {40, 1.999},  // within 2 m
      {40, -2.0},   // exactly 2 m: not strictly within
  };
  Interference i = interference(shooter, kPosts, opponents, params);
  EXPECT_EQ(i.in_triangle, 1);
  EXPECT_EQ(i.pressing, 2);

  params.press_radius = 3;
  EXPECT_EQ(interference(shooter, kPosts, opponents, params).pressing, 3);
  params.xi_triangle_rule = false;
  i = interference(shooter, kPosts, opponents, params);
  EXPECT_EQ(i.in_triangle, 0);
  EXPECT_EQ(i.pressing, 4);
  params.xi_press_rule = false;
  EXPECT_EQ(interference(shooter, kPosts, opponents, params).xi(), 0);
}

TEST(Interference, OnTheTriangleEdgeIsNotStrictlyInside) {
  ModelParams params;
  params.xi_press_rule = false;
  // On the segment from the shooter to post 1.
  const Vec2 shooter(42.5, -7.01);
  EXPECT_EQ(interference(shooter, kPosts, std::vector<Vec2>{{47.5, -7.01}}, params).xi(), 0);
  // The shooter on the goal line: the triangle is degenerate.
  EXPECT_EQ(interference(Vec2(52.5, 0), kPosts, std::vector<Vec2>{{52.5, 1}}, params).xi(), 0);
}

ShooterContext random_context(std::mt19937& rng, Side side, int count) {
  std::uniform_real_distribution<double> x(-52.5, 52.5), y(-34, 34);
  ShooterContext ctx;
  ctx.attacking = side;
  ctx.kick = {0.02, 0.027};
  for (int i = 0; i < count; ++i) ctx.opponents.emplace_back(x(rng), y(rng));
  return ctx;
}

void expect_grid_matches_oracle(const GridSpec& spec, const ShooterContext& ctx) {
  ShootingGrid grid(spec);
  grid.evaluate_shooting(kPitch, ctx);
  const ReferenceGrid ref = shooting_grid_reference(spec, kPitch, ctx);
  ASSERT_EQ((grid.xi() != ref.xi).count(), 0) << "xi differs in some cells";
  const double diff = (grid.shooting().cast<double>() - ref.shooting).abs().maxCoeff();
  EXPECT_LE(diff, 1e-5);
}

TEST(ShootingGrid, MatchesTheScalarOracleOnTheFullGrid) {
  std::mt19937 rng(42);
  const GridSpec spec = pitch_grid(kPitch, 1050, 680);
  expect_grid_matches_oracle(spec, random_context(rng, Side::Left, 11));
  expect_grid_matches_oracle(spec, random_context(rng, Side::Right, 11));
}

TEST(ShootingGrid, MatchesTheOracleForManyScenesAndRules) {
  std::mt19937 rng(1);
  const GridSpec spec = pitch_grid(kPitch, 211, 137);
  for (int scene = 0; scene < 40; ++scene) {
    ShooterContext ctx = random_context(rng, scene % 2 ? Side::Left : Side::Right, 11);
    ctx.params.press_radius = 0.5 + scene * 0.25;
    ctx.params.xi_triangle_rule = scene % 3 != 1;
    ctx.params.xi_press_rule = scene % 3 != 2;
    ctx.params.d_unit = 1 + scene % 4;
    // Opponents on grid points and on the goal line: the degenerate cases.
    ctx.opponents.emplace_back(spec.cell_x(scene * 5), spec.cell_y(scene * 3));
    ctx.opponents.emplace_back(52.5, -7.01 + 0.3 * scene);
    SCOPED_TRACE(scene);
    expect_grid_matches_oracle(spec, ctx);
  }
}

TEST(ShootingGrid, MatchesTheOracleBeyondTheGoalLinesAndOnOddGrids) {
  std::mt19937 rng(77);
  GridSpec spec;
  spec.columns = 301;
  spec.rows = 97;
  spec.x_min = -60;
  spec.x_max = 58;
  spec.y_min = -40;
  spec.y_max = 30;
  for (int scene = 0; scene < 10; ++scene) {
    ShooterContext ctx = random_context(rng, scene % 2 ? Side::Left : Side::Right, 11);
    ctx.opponents.emplace_back(56, 3);    // behind the left-attacked goal
    ctx.opponents.emplace_back(-52.5, 7.01);  // on a post
    SCOPED_TRACE(scene);
    expect_grid_matches_oracle(spec, ctx);
  }
}

TEST(ShootingGrid, DefensiveMatchesTheOracle) {
  const GridSpec spec = pitch_grid(kPitch, 1050, 680);
  ShootingGrid grid(spec);
  for (const Side side : {Side::Left, Side::Right}) {
    grid.evaluate_defensive(kPitch, side, 1.0);
    const Eigen::ArrayXXd ref = defensive_grid_reference(spec, kPitch, side, 1.0);
    EXPECT_LE((grid.defensive().cast<double>() - ref).abs().maxCoeff(), 1e-6);
  }
}

TEST(ShootingGrid, ReEvaluatesInPlaceWithoutReallocating) {
  std::mt19937 rng(9);
  ShootingGrid grid(pitch_grid(kPitch, 105, 68));
  const float* before = grid.shooting().data();
  grid.evaluate_shooting(kPitch, random_context(rng, Side::Left, 11));
  const Eigen::ArrayXXf first = grid.shooting();
  grid.evaluate_shooting(kPitch, random_context(rng, Side::Left, 11));
  EXPECT_EQ(grid.shooting().data(), before);
  EXPECT_TRUE((grid.shooting() != first).any());
}

TEST(ShootingGrid, ShooterContextFromTheWorld) {
  WorldState world;
  world.player(Side::Left, 9).state = player_state::kStand;
  world.player(Side::Left, 9).type_id = 1;
  world.player(Side::Right, 3).state = player_state::kStand;
  world.player(Side::Right, 3).position = Vec2(40, 2);
  PlayerTypes types(2);
  types[0].id = 0;
  types[1].id = 1;
  types[1].kick_power_rate = 0.02;
  const ShooterContext ctx = shooter_context(world, Side::Left, 9, types, ModelParams{});
  EXPECT_EQ(ctx.kick.f, 0.02);
  EXPECT_EQ(ctx.kick.f_max, 0.027);
  ASSERT_EQ(ctx.opponents.size(), 1u);
  EXPECT_EQ(ctx.opponents[0], Vec2(40, 2));
  EXPECT_EQ(shooter_context(world, Side::Left, std::nullopt, types, {}).kick.f, 0.027);
}

TEST(Atan2Upper, AgreesWithStdAtan2) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> y(0, 2000), x(-2000, 2000);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const float a = y(rng), b = x(rng);
    worst = std::max(worst, std::abs(double(atan2_upper(a, b)) - std::atan2(double(a), double(b))));
  }
  EXPECT_LT(worst, 5e-7);
  EXPECT_EQ(atan2_upper(0, 0), 0.0f);
  EXPECT_NEAR(atan2_upper(0, -1), 3.14159265f, 1e-6);
  EXPECT_NEAR(atan2_upper(1, 0), 1.57079633f, 1e-6);
}

}  // namespace
}  // namespace model
