// A ball left alone: how far it rolls (|v| / (1 - decay)) and whether its course ends in a goal.
#include <gtest/gtest.h>

#include <cmath>

#include "model/ball_course.h"

namespace model {
namespace {

Ball ball(Vec2 at, Vec2 v) { return Ball{at, v}; }

TEST(BallCourse, RollingDistanceIsTheGeometricSeriesOfTheDecay) {
  EXPECT_DOUBLE_EQ(rolling_distance(ball({0, 0}, {3, 4})), 5 / (1 - 0.94));
  EXPECT_DOUBLE_EQ(rolling_distance(ball({0, 0}, {1, 0}), 0.5), 2.0);
  EXPECT_DOUBLE_EQ(rolling_distance(ball({0, 0}, {1, 0}), 1.5), 1 / (1 - 0.94));  // nonsense decay: default
  EXPECT_EQ(rolling_distance(ball({0, 0}, {NAN, 0})), 0);
}

TEST(BallCourse, AFastBallAimedBetweenThePostsHeadsIntoThatGoal) {
  const FieldGeometry field;
  EXPECT_EQ(heading_into_goal(ball({40, 0}, {2, 0}), field), Side::Left);     // 12.5 m of 33 m
  EXPECT_EQ(heading_into_goal(ball({-40, 3}, {-3, 0.5}), field), Side::Right);
  EXPECT_EQ(heading_into_goal(ball({40, 0}, {2, 1.1}), field), Side::Left);   // y 6.9 at the line
}

TEST(BallCourse, SlowWideStillOrOutgoingBallsDoNot) {
  const FieldGeometry field;
  EXPECT_FALSE(heading_into_goal(ball({40, 0}, {0.5, 0}), field));   // stops after 8.3 m
  EXPECT_FALSE(heading_into_goal(ball({40, 0}, {2, 2}), field));     // crosses at y 12.5
  EXPECT_FALSE(heading_into_goal(ball({40, 0}, {-2, 0}), field));    // away from the near goal, 92.5 m short
  EXPECT_FALSE(heading_into_goal(ball({40, 0}, {0, 0}), field));
  EXPECT_FALSE(heading_into_goal(ball({53, 0}, {1, 0}), field));     // already behind the line
  EXPECT_FALSE(heading_into_goal(ball({40, 0}, {INFINITY, 0}), field));
}

}  // namespace
}  // namespace model
