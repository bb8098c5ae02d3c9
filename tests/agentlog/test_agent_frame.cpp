// The right side's turn to the server's frame (agent-debug.md 3.5) for the shape kinds the
// fixture has no line of: a rectangle keeps its size with its corner moved to the turned
// bottom-right, arcs and sectors turn their start by 180 degrees and keep their span.
#include <gtest/gtest.h>

#include "agentlog/agent_frame.h"

using namespace agentlog;

TEST(AgentFrame, RectangleTurnsAboutTheCentreSpot) {
  Shape rect;
  rect.kind = ShapeKind::Rect;
  rect.x = 10;  // left
  rect.y = -3;  // top
  rect.w = 4;
  rect.h = 2;
  to_server_frame(rect, model::Side::Right);
  // Agent-frame corners (10,-3)..(14,-1) become (-14,1)..(-10,3).
  EXPECT_DOUBLE_EQ(rect.x, -14);
  EXPECT_DOUBLE_EQ(rect.y, 1);
  EXPECT_DOUBLE_EQ(rect.w, 4);
  EXPECT_DOUBLE_EQ(rect.h, 2);
}

TEST(AgentFrame, ArcAndSectorTurnTheirStart) {
  Shape sector;
  sector.kind = ShapeKind::Sector;
  sector.x = 10;
  sector.y = -3;
  sector.r_min = 1;
  sector.r_max = 5;
  sector.start = -30;
  sector.span = 60;
  to_server_frame(sector, model::Side::Right);
  EXPECT_DOUBLE_EQ(sector.x, -10);
  EXPECT_DOUBLE_EQ(sector.y, 3);
  EXPECT_DOUBLE_EQ(sector.start, 150);
  EXPECT_DOUBLE_EQ(sector.span, 60);
  EXPECT_DOUBLE_EQ(sector.r_min, 1);
  Shape arc;
  arc.kind = ShapeKind::Arc;
  arc.start = 170;
  to_server_frame(arc, model::Side::Right);
  EXPECT_DOUBLE_EQ(arc.start, -10);
  EXPECT_FALSE(std::signbit(arc.x));  // a turned 0 is 0, not -0
}

TEST(AgentFrame, LeftSideIsUnchangedAndAnglesNormalise) {
  Shape line;
  line.kind = ShapeKind::Line;
  line.x = 1;
  line.x2 = -2;
  to_server_frame(line, model::Side::Left);
  EXPECT_DOUBLE_EQ(line.x, 1);
  EXPECT_DOUBLE_EQ(line.x2, -2);
  EXPECT_DOUBLE_EQ(normalize_degrees(-107 + 180), 73);
  EXPECT_DOUBLE_EQ(normalize_degrees(180 + 180), 0);
  EXPECT_DOUBLE_EQ(normalize_degrees(-180), 180);
}
