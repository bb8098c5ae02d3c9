// Property and exact-value tests of Models 1-3, formula (2) and the gradients.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "model/evaluation.h"
#include "model/iso_angle_arc.h"
#include "model/visual_angle.h"

namespace model {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ShootingSuccess, CertainOnTheGoalLineWithoutInterference) {  // hypothesis 1
  EXPECT_DOUBLE_EQ(shooting_success(0, kPi, 0.5, 1.0, 0), 1.0);
  EXPECT_DOUBLE_EQ(shooting_success(0, kPi, 1.0, 1.0, 0), 1.0);
}

TEST(ShootingSuccess, ImpossibleOnTheExtendedGoalLine) {  // hypothesis 2
  EXPECT_DOUBLE_EQ(shooting_success(0, 0, 1.0, 1.0, 0), 0.0);
  EXPECT_DOUBLE_EQ(shooting_success(0, 0, 0.3, 1.0, 4), 0.0);
}

TEST(ShootingSuccess, ExactValue) {
  // d = 1, alpha = pi/2, f = f_max, xi = 1: A = 1/8, B = 1/4, (1/8 + 1/4 * 7/8) / 2.
  EXPECT_NEAR(shooting_success(1, kPi / 2, 1, 1, 1), (0.125 + 0.25 * 0.875) / 2, 1e-15);
}

TEST(ShootingSuccess, StaysInUnitRangeAndIsMonotone) {  // hypotheses 3 and 4
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d_dist(0, 120), a_dist(0, kPi), f_dist(0, 1);
  std::uniform_int_distribution<int> xi_dist(0, 11);
  for (int i = 0; i < 20000; ++i) {
    const double d = d_dist(rng), alpha = a_dist(rng), f_max = 0.01 + f_dist(rng);
    const double f = f_max * f_dist(rng);
    const int xi = xi_dist(rng);
    const double s = shooting_success(d, alpha, f, f_max, xi);
    ASSERT_GE(s, 0.0);
    ASSERT_LE(s, 1.0);
    if (alpha > 1e-6) {
      ASSERT_LT(shooting_success(d + 0.5, alpha, f, f_max, xi), s);
      ASSERT_LT(shooting_success(d, alpha, f, f_max, xi + 1), s);
      ASSERT_GT(shooting_success(d, std::min(kPi, alpha * 1.1), f, f_max, xi), s);
      if (f < f_max * 0.99) {
        ASSERT_GT(shooting_success(d, alpha, f + 0.01 * f_max, f_max, xi), s);
      }
    }
  }
}

TEST(Defensive, PropertiesAndPaperGradient) {
  EXPECT_DOUBLE_EQ(defensive(0, kPi), 1.0);
  EXPECT_DOUBLE_EQ(defensive(0, 0), 0.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d_dist(0, 100), a_dist(0.01, kPi - 0.01);
  for (int i = 0; i < 2000; ++i) {
    const double d = d_dist(rng), alpha = a_dist(rng);
    const double v = defensive(d, alpha);
    ASSERT_GE(v, 0.0);
    ASSERT_LE(v, 1.0);
    ASSERT_LT(defensive(d + 0.1, alpha), v);
    ASSERT_GT(defensive(d, alpha + 0.01), v);
    // formula (4) against central differences in (d, alpha)
    const Eigen::Vector2d g = paper_gradient(d, alpha);
    const double h = 1e-6;
    ASSERT_NEAR(g.x(), (defensive(d + h, alpha) - defensive(d - h, alpha)) / (2 * h), 1e-7);
    ASSERT_NEAR(g.y(), (defensive(d, alpha + h) - defensive(d, alpha - h)) / (2 * h), 1e-7);
  }
}

TEST(VisualAngle, EqualsThePapersArccosAwayFromDegeneratePoints) {
  const FieldGeometry field;
  const GoalPosts posts = goal_posts(field, 52.5);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(-52, 52), y(-34, 34);
  for (int i = 0; i < 5000; ++i) {
    const Vec2 p(x(rng), y(rng));
    const double alpha = visual_angle(p, posts);
    if (alpha < 1e-3 || alpha > kPi - 1e-3) continue;
    ASSERT_NEAR(alpha, visual_angle_arccos(p, posts), 1e-9) << p.transpose();
  }
}

TEST(VisualAngle, DegeneratePoints) {
  const FieldGeometry field;
  const GoalPosts posts = goal_posts(field, 52.5);
  EXPECT_DOUBLE_EQ(visual_angle(Vec2(52.5, 0), posts), kPi);    // between the posts
  EXPECT_DOUBLE_EQ(visual_angle(Vec2(52.5, 20), posts), 0.0);   // extended goal line
  EXPECT_DOUBLE_EQ(visual_angle(posts.first, posts), 0.0);      // at a post
  EXPECT_NEAR(visual_angle(Vec2(52.5 - 7.01, 0), posts), kPi / 2, 1e-12);
}

TEST(GoalLineDistance, AlongXOnlyInDUnits) {
  EXPECT_DOUBLE_EQ(goal_line_distance(40, 52.5, 1), 12.5);
  EXPECT_DOUBLE_EQ(goal_line_distance(40, 52.5, 2.5), 5.0);
  EXPECT_DOUBLE_EQ(goal_line_distance(-40, -52.5, 1), 12.5);
}

TEST(FieldGradient, ClosedFormEqualsCentralDifferences) {
  const FieldGeometry field;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-50, 50), y(-33, 33);
  for (const double goal_x : {52.5, -52.5}) {
    for (const double d_unit : {1.0, 5.0}) {
      const GoalPosts posts = goal_posts(field, goal_x);
      const auto D = [&](const Vec2& p) {
        return defensive(goal_line_distance(p.x(), goal_x, d_unit), visual_angle(p, posts));
      };
      for (int i = 0; i < 1000; ++i) {
        const Vec2 p(x(rng), y(rng));
        const double h = 1e-5;
        const Vec2 fd((D(p + Vec2(h, 0)) - D(p - Vec2(h, 0))) / (2 * h),
                      (D(p + Vec2(0, h)) - D(p - Vec2(0, h))) / (2 * h));
        const Vec2 g = field_gradient(p, field, goal_x, d_unit);
        ASSERT_NEAR(g.x(), fd.x(), 1e-8 + 1e-5 * fd.norm()) << p.transpose();
        ASSERT_NEAR(g.y(), fd.y(), 1e-8 + 1e-5 * fd.norm()) << p.transpose();
      }
    }
  }
}

TEST(FieldGradient, PointsTowardsTheGoal) {
  const FieldGeometry field;
  const Vec2 g = field_gradient(Vec2(-30, 0), field, -52.5, 1);
  EXPECT_LT(g.x(), 0);
  EXPECT_NEAR(g.y(), 0, 1e-15);
  EXPECT_GT(field_gradient(Vec2(-40, -20), field, -52.5, 1).y(), 0);  // towards y = 0
}

TEST(Believe, InverseSquareAndTrustTest) {
  EXPECT_DOUBLE_EQ(believe(10), 0.01);
  EXPECT_TRUE(trusted(believe(50), 1.0 / 2500));
  EXPECT_FALSE(trusted(believe(50.01), 1.0 / 2500));
  EXPECT_TRUE(trusted(believe(0), 1.0 / 2500));
}

TEST(IsoAngleArc, PointsOnTheArcSeeThePostsUnderItsAngle) {
  const FieldGeometry field;
  for (const double goal_x : {52.5, -52.5}) {
    const GoalPosts posts = goal_posts(field, goal_x);
    for (const double alpha : {0.2, 0.5, 1.0, kPi / 2, 2.0, 2.8}) {
      const IsoAngleArc arc = iso_angle_arc(field, goal_x, alpha);
      EXPECT_NEAR((posts.first - arc.center).norm(), arc.radius, 1e-9);
      EXPECT_NEAR((posts.second - arc.center).norm(), arc.radius, 1e-9);
      const auto lines = iso_angle_arc_polylines(arc, field, goal_x, 128);
      ASSERT_FALSE(lines.empty()) << alpha;
      int checked = 0;
      for (const auto& line : lines) {
        for (const Vec2& p : line) {
          EXPECT_LE(std::abs(p.x()), 52.5 + 1e-9);
          EXPECT_LE(std::abs(p.y()), 34 + 1e-9);
          if ((p - posts.first).norm() < 1e-6 || (p - posts.second).norm() < 1e-6) continue;
          EXPECT_NEAR(visual_angle(p, posts), alpha, 1e-9) << p.transpose();
          ++checked;
        }
      }
      EXPECT_GT(checked, 10);
    }
  }
}

TEST(IsoAngleArc, DegenerateAnglesStayFinite) {
  const FieldGeometry field;
  for (const double alpha : {0.0, -1.0, kPi, 4.0, std::nan("")}) {
    const IsoAngleArc arc = iso_angle_arc(field, 52.5, alpha);
    EXPECT_TRUE(std::isfinite(arc.radius) && std::isfinite(arc.center.x())) << alpha;
    for (const auto& line : iso_angle_arc_polylines(arc, field, 52.5))
      for (const Vec2& p : line) EXPECT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()));
  }
}

}  // namespace
}  // namespace model
