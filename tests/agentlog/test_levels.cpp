// librcsc's level names and masks as --levels and the panel read them.
#include <gtest/gtest.h>

#include "agentlog/levels.h"

using namespace agentlog;

TEST(AgentLevels, NamesMasksAndTheirUnion) {
  EXPECT_EQ(parse_levels("TEAM"), 65536u);
  EXPECT_EQ(parse_levels("pass,team"), 256u | 65536u);
  EXPECT_EQ(parse_levels("ACTION|TEAM"), 65544u);  // the observed "171,0 65544 M" line
  EXPECT_EQ(parse_levels("ACTION_CHAIN"), 1u << 19);
  EXPECT_EQ(parse_levels("ACT_SEQ"), 1u << 19);
  EXPECT_EQ(parse_levels("PLAN"), 1u << 20);
  EXPECT_EQ(parse_levels("TRAINING"), 0x80000000u);
  EXPECT_EQ(parse_levels("LEVEL_22"), 1u << 21);
  EXPECT_EQ(parse_levels("all"), kAllLevels);
  EXPECT_EQ(parse_levels("none"), 0u);
  EXPECT_EQ(parse_levels("-1"), kAllLevels);               // LEVEL_ANY as printed
  EXPECT_EQ(parse_levels("-2147483648"), 0x80000000u);     // TRAINING as printed
  EXPECT_EQ(parse_levels("0x10100"), 65536u | 256u);
  EXPECT_FALSE(parse_levels("PASSES"));
  EXPECT_FALSE(parse_levels("LEVEL_33"));
  EXPECT_FALSE(parse_levels("12abc"));
  EXPECT_FALSE(parse_levels(""));
  EXPECT_EQ(level_names(65544u), "ACTION|TEAM");
  EXPECT_EQ(level_names(kAllLevels), "ANY");
  EXPECT_EQ(level_names(1u << 21), "LEVEL_22");
}
