// `fieldlens eval` and `fieldlens bench` as processes: bad arguments exit 2, --json has the
// documented keys.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "tests/support/cli_run.h"

namespace {

using fieldlens::test::CliRun;

CliRun run_fieldlens(const std::string& args) { return fieldlens::test::run_fieldlens(args); }

CliRun run_eval(const std::string& args) { return run_fieldlens("eval " + args); }

TEST(EvalCommand, BadArgumentsExitWithCode2) {
  for (const char* args : {
           "--y 1",                               // --x missing
           "--x abc --y 1",                       // not a number
           "--x nan --y 1",                       // not finite
           "--x 1 --y inf",
           "--x 1 --y 1 --side q",
           "--x 1 --y 1 --opponents '1,2;3'",     // unparsable opponents
           "--x 1 --y 1 --opponents '1,2;a,b'",
           "--x 1 --y 1 --opponents '1,2' --xi 1",  // both ways of giving xi
           "--x 1 --y 1 --xi -1",
           "--x 1 --y 1 --d-unit -1",
           "--x 1 --y 1 --d-unit 0",
           "--x 1 --y 1 --f 2 --fmax 1",          // f > f_max
           "--x 1 --y 1 --press-radius -2",
           "--x 1 --y 1 --bogus",
       }) {
    EXPECT_EQ(run_eval(args).exit_code, 2) << args;
  }
}

TEST(EvalCommand, JsonHasTheDocumentedKeysAndValues) {
  // alpha = pi/2 at 7.01 m (half the goal width) in front of the goal centre.
  const CliRun r = run_eval("--x 45.49 --y 0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  for (const char* key : {"d", "alpha", "xi", "shooting_success", "defensive", "field_gradient",
                          "paper_gradient"})
    EXPECT_TRUE(j.contains(key)) << key;
  const double pi = std::numbers::pi;
  EXPECT_NEAR(j["d"].get<double>(), 7.01, 1e-9);
  EXPECT_NEAR(j["alpha"].get<double>(), pi / 2, 1e-9);
  EXPECT_EQ(j["xi"].get<int>(), 0);
  const double a = 0.5 / (8.01 * 8.01), b = 0.5 / 8.01;  // formula (1), f = f_max
  EXPECT_NEAR(j["shooting_success"].get<double>(), a + b * (1 - a), 1e-12);
  ASSERT_EQ(j["field_gradient"].size(), 2u);
  EXPECT_LT(j["field_gradient"][0].get<double>(), 0);  // own goal at x = -52.5
  ASSERT_EQ(j["paper_gradient"].size(), 2u);
  EXPECT_GT(j["paper_gradient"][1].get<double>(), 0);
}

TEST(EvalCommand, OpponentsGiveXiAndRightSideAttacksMinusX) {
  CliRun r = run_eval("--x 40 --y 0 --opponents '50,0; 39,1; 0,0' --json");
  ASSERT_EQ(r.exit_code, 0);
  nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["xi"].get<int>(), 2);
  EXPECT_EQ(j["xi_in_triangle"].get<int>(), 1);
  EXPECT_EQ(j["xi_pressing"].get<int>(), 1);

  r = run_eval("--x -40 --y 0 --side r --xi 3 --d-unit 2 --json");
  ASSERT_EQ(r.exit_code, 0);
  j = nlohmann::json::parse(r.output);
  EXPECT_NEAR(j["d"].get<double>(), 6.25, 1e-12);
  EXPECT_EQ(j["xi"].get<int>(), 3);
  EXPECT_GT(j["field_gradient"][0].get<double>(), 0);  // right's own goal at +52.5
}

TEST(EvalCommand, TableWithoutJson) {
  const CliRun r = run_eval("--x 40 --y 5");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("Shooting_Success"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("grad D (field)"), std::string::npos) << r.output;
}

TEST(BenchCommand, UnknownNameExits2AndJsonHasEachName) {
  EXPECT_EQ(run_fieldlens("bench no_such_benchmark").exit_code, 2);
  const CliRun r = run_fieldlens("bench decide_all --json");
  ASSERT_EQ(r.exit_code, 0);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  ASSERT_TRUE(j.contains("decide_all"));
  EXPECT_GT(j["decide_all"].get<double>(), 0);
  EXPECT_EQ(j.size(), 1u);
}

}  // namespace
