// The offside line: second-last opponent, ball, half-way line, per attacking side.
#include <gtest/gtest.h>

#include "model/offside_line.h"

namespace model {
namespace {

void put(WorldState& w, Side side, int unum, double x, double y = 0) {
  Player& p = w.player(side, unum);
  p.side = side;
  p.unum = unum;
  p.state = player_state::kStand;
  p.position = {x, y};
}

TEST(OffsideLine, IsTheSecondLastOpponentWhenAheadOfTheBall) {
  WorldState w;
  put(w, Side::Right, 1, 50);  // goalie
  put(w, Side::Right, 2, 30);
  put(w, Side::Right, 3, 20);
  put(w, Side::Left, 9, 35);   // attackers do not move the line
  w.ball.position = {10, 0};
  EXPECT_DOUBLE_EQ(offside_line_x(w, Side::Left), 30);
}

TEST(OffsideLine, FollowsTheBallAndNeverComesIntoTheOwnHalf) {
  WorldState w;
  put(w, Side::Right, 1, 50);
  put(w, Side::Right, 2, 30);
  w.ball.position = {40, 0};
  EXPECT_DOUBLE_EQ(offside_line_x(w, Side::Left), 40);
  w.ball.position = {-20, 0};
  put(w, Side::Right, 2, -10);
  EXPECT_DOUBLE_EQ(offside_line_x(w, Side::Left), 0);
}

TEST(OffsideLine, RightSideAttacksTowardsNegativeX) {
  WorldState w;
  put(w, Side::Left, 1, -50);
  put(w, Side::Left, 4, -25);
  put(w, Side::Left, 5, -12);
  put(w, Side::Right, 9, -40);
  w.ball.position = {-5, 3};
  EXPECT_DOUBLE_EQ(offside_line_x(w, Side::Right), -25);
  w.player(Side::Left, 4).state = 0;  // off the pitch: the next one counts
  EXPECT_DOUBLE_EQ(offside_line_x(w, Side::Right), -12);
}

TEST(OffsideLine, WithOneOpponentTheBallOrHalfWayLineDecides) {
  WorldState w;
  put(w, Side::Right, 1, 50);
  w.ball.position = {20, 0};
  EXPECT_DOUBLE_EQ(offside_line_x(w, Side::Left), 20);
}

}  // namespace
}  // namespace model
