// `fieldlens decide` as a user runs it: each hand-built scene's expectation, exit codes,
// a real log's cycle and its stoppage sub-steps.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "monitor/rcg_reader.h"
#include "tests/support/cli_run.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using ProcessRun = fieldlens::test::CliRun;

ProcessRun run_fieldlens(const std::string& args) { return fieldlens::test::run_fieldlens(args); }

json decide_json(const std::string& args) {
  const ProcessRun r = run_fieldlens("decide " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << args;
  return json::parse(r.output, nullptr, false);
}

const json* find_player(const json& out, const json& want) {
  for (const json& p : out["players"])
    if (p["side"] == want["side"] && p["unum"] == want["unum"]) return &p;
  return nullptr;
}

// Numbers within 1e-6, everything else equal.
void expect_same(const json& got, const json& want, const std::string& where) {
  if (want.is_number()) {
    ASSERT_TRUE(got.is_number()) << where << ": got " << got;
    EXPECT_NEAR(got.get<double>(), want.get<double>(), 1e-6) << where;
  } else if (want.is_array()) {
    ASSERT_TRUE(got.is_array() && got.size() == want.size()) << where << ": got " << got;
    for (std::size_t i = 0; i < want.size(); ++i)
      expect_same(got[i], want[i], where + "[" + std::to_string(i) + "]");
  } else {
    EXPECT_EQ(got, want) << where;
  }
}

fs::path scenes_dir() { return fs::path(FIELDLENS_SOURCE_DIR) / "tests/scenes"; }

TEST(DecideCommand, EveryHandBuiltSceneDecidesAsItsExpectationSays) {
  int scenes = 0;
  for (const auto& entry : fs::directory_iterator(scenes_dir())) {
    if (entry.path().extension() != ".json") continue;
    ++scenes;
    const std::string name = entry.path().filename().string();
    std::ifstream in(entry.path());
    const json expect = json::parse(in)["expect"];
    const json out = decide_json("--scene " + entry.path().string());
    ASSERT_TRUE(out.is_object()) << name;
    expect_same(out["possession"], expect["possession"], name + ": possession");
    ASSERT_TRUE(out["ball_holder"].is_object()) << name;
    EXPECT_EQ(out["ball_holder"]["side"], expect["ball_holder"]["side"]) << name;
    EXPECT_EQ(out["ball_holder"]["unum"], expect["ball_holder"]["unum"]) << name;
    for (const json& want : expect["players"]) {
      const json* got = find_player(out, want);
      ASSERT_NE(got, nullptr) << name << ": " << want;
      const std::string who = name + ": " + want["side"].get<std::string>() +
                              std::to_string(want["unum"].get<int>());
      for (const auto& [key, value] : want.items()) {
        if (key == "target_x_below") {
          ASSERT_TRUE((*got)["target"].is_array()) << who;
          EXPECT_LT((*got)["target"][0].get<double>(), value.get<double>()) << who;
        } else {
          expect_same((*got)[key], value, who + "." + key);
        }
      }
    }
    if (expect.contains("pass_candidates")) {
      const json holder = *find_player(out, expect["ball_holder"]);
      for (const json& want : expect["pass_candidates"]) {
        const json* match = nullptr;
        for (const json& c : holder["candidates"])
          if (c["kind"] == "pass" && c["unum"] == want["unum"]) match = &c;
        ASSERT_NE(match, nullptr) << name << ": candidate " << want;
        for (const auto& [key, value] : want.items())
          expect_same((*match)[key], value, name + ": candidate." + key);
      }
    }
  }
  EXPECT_GE(scenes, 9);
}

TEST(DecideCommand, JsonHasEveryDocumentedKey) {
  const json out = decide_json("--scene " + (scenes_dir() / "pass_trusted.json").string());
  for (const char* key : {"possession", "ball_holder", "players", "cycle", "play_mode", "source",
                          "params", "formations"})
    EXPECT_TRUE(out.contains(key)) << key;
  for (const json& p : out["players"]) {
    for (const char* key : {"side", "unum", "x", "y", "d", "alpha", "xi", "f", "fmax",
                            "shooting_success", "defensive", "decision", "target", "pass_to",
                            "reason", "controlled_area"})
      EXPECT_TRUE(p.contains(key)) << key;
    EXPECT_EQ(p.contains("candidates"), p["decision"] == "pass") << p["unum"];
    EXPECT_FALSE(p["reason"].get<std::string>().empty());
  }
  // The holder's candidates: every teammate, then the 16 dribble points.
  const json& holder = out["players"][0];
  ASSERT_EQ(holder["candidates"].size(), 1u + 16u);
  EXPECT_EQ(holder["candidates"][0]["kind"], "pass");
  EXPECT_EQ(holder["candidates"][1]["kind"], "dribble");
}

TEST(DecideCommand, ModelParamsFromTheCommandLineWin) {
  const std::string scene = "--scene " + (scenes_dir() / "pass_trusted.json").string();
  // Believe of the 30.4 m pass is 1/925: a threshold above it makes 9 untrusted.
  json out = decide_json(scene + " --trust-threshold 0.002");
  EXPECT_NE(out["players"][0]["decision"], "pass");
  // A threshold of 0 makes every holder shoot.
  out = decide_json(scene + " --shoot-threshold 0");
  EXPECT_EQ(out["players"][0]["decision"], "shoot");
  out = decide_json(scene + " --d-unit 10 --press-radius 1 --formation-l 4-3-3");
  EXPECT_NEAR(out["players"][0]["d"].get<double>(), 5.25, 1e-12);  // 52.5 m / 10
  EXPECT_EQ(out["formations"]["l"], "4-3-3");
  EXPECT_EQ(out["params"]["press_radius"], 1.0);
}

TEST(DecideCommand, TextTableHasOneLinePerPlayer) {
  const ProcessRun r = run_fieldlens("decide --scene " + (scenes_dir() / "hold.json").string());
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("ball holder l 10"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("hold"), std::string::npos);
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 2 + 9);  // 2 header lines, 9 players
}

TEST(DecideCommand, BadArgumentsExit2AndBadFilesExit1) {
  const std::string scene = (scenes_dir() / "hold.json").string();
  for (const std::string& args : std::vector<std::string>{
           std::string("decide"),                                // no input
           "decide --scene " + scene + " --cycle 3",             // cycle with a scene
           "decide some.rcg",                                    // no --cycle
           "decide some.rcg --scene " + scene + " --cycle 1",    // both inputs
           "decide --scene " + scene + " --d-unit 0",
           "decide --scene " + scene + " --d-unit abc",
           "decide --scene " + scene + " --press-radius -1",
           "decide --scene " + scene + " --shoot-threshold nan",
           "decide --scene " + scene + " --trust-threshold -0.1",
           "decide --scene " + scene + " --formation-l 2-3-5",
           "decide some.rcg --cycle x",
           "decide some.rcg --cycle 1.",
           "decide some.rcg --cycle -4",
           "decide --scene " + scene + " --bogus",
       })
    EXPECT_EQ(run_fieldlens(args).exit_code, 2) << args;
  EXPECT_EQ(run_fieldlens("decide /nonexistent.rcg --cycle 1").exit_code, 1);
  EXPECT_EQ(run_fieldlens("decide --scene /nonexistent.json").exit_code, 1);
  const fs::path broken = fs::path(FIELDLENS_TEST_OUTPUT_DIR) / "broken_scene.json";
  std::ofstream(broken) << R"({"fieldlens_scene": 1, "world": {"ball": {"x": "a", "y": 0}, "players": []}})";
  EXPECT_EQ(run_fieldlens("decide --scene " + broken.string()).exit_code, 1);
}

const fs::path kGame1 = fs::path(FIELDLENS_FIXTURES_DIR) / "game1_v6.rcg.gz";

TEST(DecideCommand, RealLogCycleAndItsStoppageSubSteps) {
  if (!fs::exists(kGame1)) GTEST_SKIP() << "fixture missing: " << kGame1;
  const monitor::LoadResult r = monitor::load_rcg_file(kGame1.string());
  const monitor::Timeline& t = *r.timeline;
  ASSERT_GT(t.size(), 10u);
  // A cycle with several shows (a stoppage), if the log has one.
  std::optional<int> stoppage;
  for (std::size_t i = 0; i < t.size() && !stoppage; ++i)
    if (t.key(i).sub_step == 1) stoppage = t.key(i).cycle;

  const int cycle = t.key(t.size() / 2).cycle;
  const json out = decide_json(kGame1.string() + " --cycle " + std::to_string(cycle));
  EXPECT_EQ(out["cycle"], cycle);
  int on_pitch = 0;
  const model::WorldState w = t.world(*t.index_of(cycle, 0));
  for (const auto& p : w.players) on_pitch += p.on_pitch();
  EXPECT_EQ(out["players"].size(), static_cast<std::size_t>(on_pitch));
  EXPECT_EQ(out["sub_step"], 0);
  // Each player's dominant area: the 22 share the pitch, and each holds some of it.
  double area = 0;
  for (const json& p : out["players"]) {
    EXPECT_GT(p["controlled_area"].get<double>(), 0) << p["side"] << p["unum"];
    area += p["controlled_area"].get<double>();
  }
  EXPECT_NEAR(area, 105.0 * 68.0, 1e-6);

  const int last = t.key(t.size() - 1).cycle;
  EXPECT_EQ(run_fieldlens("decide " + kGame1.string() + " --cycle " + std::to_string(last + 1000))
                .exit_code,
            2);
  if (!stoppage) GTEST_SKIP() << "no stoppage in " << kGame1;
  const std::string at = kGame1.string() + " --cycle " + std::to_string(*stoppage);
  json first = decide_json(at);
  EXPECT_EQ(first["sub_step"], 0);
  EXPECT_GE(first["source"]["sub_steps"].get<int>(), 2);
  json second = decide_json(at + ".1");
  EXPECT_EQ(second["sub_step"], 1);
  const int steps = first["source"]["sub_steps"].get<int>();
  EXPECT_EQ(run_fieldlens("decide " + at + "." + std::to_string(steps)).exit_code, 2);
}

}  // namespace

namespace {

TEST(DecideCommand, SavedSceneOfALogShowDecidesLikeTheLog) {
  if (!fs::exists(kGame1)) GTEST_SKIP() << "fixture missing: " << kGame1;
  const fs::path scene = fs::path(FIELDLENS_TEST_OUTPUT_DIR) / "game1_2000.json";
  fs::remove(scene);
  const std::string log_args = kGame1.string() + " --cycle 2000 --formation-r 4-3-3 --d-unit 2";
  const json from_log = decide_json(log_args + " --save-scene " + scene.string());
  ASSERT_TRUE(fs::exists(scene));
  const json from_scene = decide_json("--scene " + scene.string());
  EXPECT_EQ(from_scene["players"], from_log["players"]);
  EXPECT_EQ(from_scene["possession"], from_log["possession"]);
  EXPECT_EQ(from_scene["ball_holder"], from_log["ball_holder"]);
  EXPECT_EQ(from_scene["formations"]["r"], "4-3-3");
  EXPECT_EQ(from_scene["params"]["d_unit"], 2.0);
  EXPECT_EQ(run_fieldlens("decide --scene " + scene.string() + " --save-scene x.json").exit_code, 2);
  EXPECT_EQ(run_fieldlens("decide " + log_args + " --save-scene /nonexistent/dir/x.json").exit_code, 1);
}

}  // namespace
