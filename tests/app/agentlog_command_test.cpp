// `fieldlens agentlog` in-process on the real game5_debug game: the JSON keys the issue lists,
// the right side in the server's frame against the game log, level filters, --grep across all
// 22 logs, and a damaged log that gives its faults and keeps what was valid.
#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "app/cli/agentlog_command.h"
#include "app/cli/commands.h"
#include "tests/support/in_process_command.h"

using fieldlens::cli::AgentlogOptions;
using fieldlens::cli::run_agentlog;
using Json = nlohmann::json;

namespace {

const std::string kDir = std::string(FIELDLENS_FIXTURES_DIR) + "/game5_debug";
const std::string kGame = kDir + "/game5_v6.rcg.gz";

#define REQUIRE_FIXTURE() \
  if (!std::filesystem::exists(kGame)) GTEST_SKIP() << "game5_debug fixture absent (" << kDir << ")"

std::string gunzip(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  std::string text;
  char buf[1 << 16];
  int n = 0;
  while (f != nullptr && (n = gzread(f, buf, sizeof(buf))) > 0) text.append(buf, static_cast<std::size_t>(n));
  if (f != nullptr) gzclose(f);
  return text;
}

fieldlens::test::CommandOutput run(const AgentlogOptions& o) { return fieldlens::test::run_command(o, run_agentlog); }

std::set<std::string> keys(const Json& j) {
  std::set<std::string> k;
  for (const auto& [key, value] : j.items()) k.insert(key);
  return k;
}

// The M lines of a cycle in the raw text, by a plain prefix match.
std::size_t raw_messages(const std::string& text, int cycle) {
  std::size_t n = 0;
  std::istringstream in(text);
  const std::string prefix = std::to_string(cycle) + ",";
  for (std::string line; std::getline(in, line);) {
    if (!line.starts_with(prefix)) continue;
    const auto a = line.find(' '), b = line.find(' ', a + 1);
    n += b != std::string::npos && line.compare(b, 3, " M ") == 0;
  }
  return n;
}

}  // namespace

TEST(AgentlogCommand, JsonOfARightSidePlayerWithTheTruth) {
  REQUIRE_FIXTURE();
  AgentlogOptions o;
  o.paths = {kDir};
  o.log_path = kGame;
  o.side = "r";
  o.unum = 10;
  o.cycle = 50;
  o.json = true;
  const fieldlens::test::CommandOutput r = run(o);
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(keys(j), (std::set<std::string>{"player", "cycle", "messages", "shapes", "belief", "truth", "error"}));
  EXPECT_EQ(j["player"], (Json{{"side", "r"}, {"unum", 10}}));
  EXPECT_EQ(j["cycle"], 50);
  EXPECT_EQ(j["messages"].size(), raw_messages(gunzip(kDir + "/HeliosR-10.log.gz"), 50));
  for (const Json& m : j["messages"]) EXPECT_EQ(keys(m), (std::set<std::string>{"stopped", "level", "text"}));
  ASSERT_FALSE(j["shapes"].empty());
  for (const Json& s : j["shapes"]) {
    const std::set<std::string> k = keys(s);
    for (const char* common : {"stopped", "level", "type", "fill", "color", "x", "y"}) EXPECT_TRUE(k.contains(common));
    if (s["type"] == "circle") {
      EXPECT_TRUE(k.contains("r"));
    }
    if (s["type"] == "line") {
      EXPECT_TRUE(k.contains("x2") && k.contains("y2"));
    }
    if (s["type"] == "text") {
      EXPECT_TRUE(k.contains("text"));
    }
  }
  const Json& belief = j["belief"];
  for (const char* key : {"self", "ball", "teammates", "opponents", "unknown", "target_point", "target_teammate",
                          "message", "say"})
    EXPECT_TRUE(belief.contains(key)) << key;
  // agent-debug.md 3.5: written (2.23, 19.69) body -107; the server has (-2.2435, -19.6604) 73.399.
  EXPECT_DOUBLE_EQ(belief["self"]["x"].get<double>(), -2.23);
  EXPECT_DOUBLE_EQ(belief["self"]["y"].get<double>(), -19.69);
  EXPECT_DOUBLE_EQ(belief["self"]["body"].get<double>(), 73.0);
  EXPECT_NEAR(j["truth"]["self"]["x"].get<double>(), -2.2435, 1e-4);
  EXPECT_NEAR(j["truth"]["self"]["y"].get<double>(), -19.6604, 1e-4);
  EXPECT_LT(j["error"]["self"].get<double>(), 0.1);
  EXPECT_LT(j["error"]["ball"].get<double>(), 2.0);
  ASSERT_FALSE(j["error"]["teammates"].empty());
  for (const Json& e : j["error"]["teammates"]) EXPECT_LT(e["distance"].get<double>(), 10.0);
  EXPECT_EQ(j["truth"]["teammates"].size(), 10u);
  EXPECT_EQ(j["truth"]["opponents"].size(), 11u);
}

TEST(AgentlogCommand, SidesFromTheDclAndLevelFilter) {
  REQUIRE_FIXTURE();
  AgentlogOptions o;
  o.paths = {kDir + "/HeliosL-7.log.gz", kDir + "/HeliosL-7.dcl.gz"};
  o.side = "l";
  o.unum = 7;
  o.cycle = 120;
  o.json = true;
  const fieldlens::test::CommandOutput all = run(o);
  ASSERT_EQ(all.code, 0) << all.err;
  const Json ja = Json::parse(all.out);
  EXPECT_FALSE(ja.contains("truth"));  // no game log
  o.levels = "TEAM";
  const Json jt = Json::parse(run(o).out);
  ASSERT_FALSE(jt["messages"].empty());
  EXPECT_LT(jt["messages"].size(), ja["messages"].size());
  for (const Json& m : jt["messages"]) EXPECT_NE(m["level"].get<std::uint32_t>() & 65536u, 0u);
  o.levels = "NOT_A_LEVEL";
  EXPECT_EQ(run(o).code, fieldlens::cli::kExitBadUsage);
  o.levels = "all";
  o.side = "r";  // HeliosL is left: no such player among these files
  const fieldlens::test::CommandOutput missing = run(o);
  EXPECT_EQ(missing.code, fieldlens::cli::kExitFailure);
  EXPECT_NE(missing.err.find("HeliosL=l"), std::string::npos);
}

TEST(AgentlogCommand, TextOutput) {
  REQUIRE_FIXTURE();
  AgentlogOptions o;
  o.paths = {kDir};
  o.log_path = kGame;
  o.side = "r";
  o.unum = 4;
  o.cycle = 68;
  const fieldlens::test::CommandOutput r = run(o);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("player r 4 (HeliosR), cycle 68"), std::string::npos);
  EXPECT_NE(r.out.find("68,30 "), std::string::npos);  // the last stopped step of the foul
  EXPECT_NE(r.out.find("belief (stopped 0, server frame):"), std::string::npos);
  EXPECT_NE(r.out.find("error (m): self "), std::string::npos);
}

TEST(AgentlogCommand, GrepAcrossEveryPlayer) {
  REQUIRE_FIXTURE();
  const std::string needle = "(updatePasser) no passer";
  std::size_t expected = 0;
  for (const char* team : {"HeliosL", "HeliosR"}) {
    for (int unum = 1; unum <= 11; ++unum) {
      std::istringstream in(gunzip(kDir + "/" + team + "-" + std::to_string(unum) + ".log.gz"));
      int last = -1;
      for (std::string line; std::getline(in, line);) {
        if (line.find(needle) == std::string::npos) continue;
        const int cycle = std::stoi(line);
        expected += cycle != last;
        last = cycle;
      }
    }
  }
  ASSERT_GT(expected, 0u);
  AgentlogOptions o;
  o.paths = {kDir};
  o.grep = needle;
  o.json = true;
  const fieldlens::test::CommandOutput r = run(o);
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = Json::parse(r.out);
  ASSERT_EQ(j["matches"].size(), expected);
  std::set<std::string> sides;
  for (const Json& m : j["matches"]) sides.insert(m["player"]["side"].get<std::string>());
  EXPECT_EQ(sides, (std::set<std::string>{"l", "r"}));
  o.side = "r";
  o.unum = 9;
  const Json one = Json::parse(run(o).out);
  ASSERT_FALSE(one["matches"].empty());
  for (const Json& m : one["matches"]) EXPECT_EQ(m["player"], (Json{{"side", "r"}, {"unum", 9}}));
}

TEST(AgentlogCommand, DamagedLogGivesItsFaultsAndKeepsTheRest) {
  REQUIRE_FIXTURE();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fieldlens_agentlog_damaged";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string text = gunzip(kDir + "/HeliosR-3.log.gz");
  const std::size_t cut = text.find("\n200,0 ") + 5;
  { std::ofstream(dir / "HeliosR-3.log", std::ios::binary) << text.substr(0, cut) << "\x01\xff garbage"; }
  std::filesystem::copy_file(kDir + "/HeliosR-3.dcl.gz", dir / "HeliosR-3.dcl.gz");
  AgentlogOptions o;
  o.paths = {dir.string()};
  o.side = "r";
  o.unum = 3;
  o.cycle = 150;
  o.json = true;
  const fieldlens::test::CommandOutput r = run(o);
  EXPECT_EQ(r.code, fieldlens::cli::kExitFailure);
  EXPECT_NE(r.err.find((dir / "HeliosR-3.log").string() + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(byte " + std::to_string(cut - 4) + ")"), std::string::npos) << r.err;
  const Json j = Json::parse(r.out);  // cycle 150 is before the damage: all there
  EXPECT_EQ(j["messages"].size(), raw_messages(text, 150));
  EXPECT_FALSE(j["belief"].is_null());
  std::filesystem::remove_all(dir);
}
