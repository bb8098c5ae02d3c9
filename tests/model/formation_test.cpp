// Formation parsing: the shipped files and every error naming the file and the field.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "model/formation.h"

namespace model {
namespace {

std::string read_asset(const std::string& name) {
  std::ifstream in(std::string(FIELDLENS_SOURCE_DIR) + "/assets/formations/" + name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Formation, ShippedFormationsParse) {
  for (const char* name : {"4-4-2.json", "4-3-3.json"}) {
    const std::string text = read_asset(name);
    ASSERT_FALSE(text.empty()) << name;
    const Result<Formation> f = parse_formation(text, name);
    ASSERT_TRUE(f.ok()) << f.error();
    EXPECT_EQ(f->columns, 5);
    EXPECT_EQ(f->role(1).role, "goalie");
    for (int unum = 1; unum <= 11; ++unum) EXPECT_EQ(f->role(unum).unum, unum);
  }
  EXPECT_EQ(parse_formation(read_asset("4-4-2.json"), "x")->name, "4-4-2");
  EXPECT_EQ(parse_formation(read_asset("4-3-3.json"), "x")->name, "4-3-3");
}

TEST(Formation, RightSideIsTheLeftTurnedBy180Degrees) {
  const Formation f = parse_formation(read_asset("4-4-2.json"), "4-4-2.json").value();
  const FieldGeometry field;
  EXPECT_TRUE(home_position(2, Side::Left, f, field).isApprox(Vec2(-25, -24)));
  EXPECT_TRUE(home_position(2, Side::Right, f, field).isApprox(Vec2(25, 24)));
  EXPECT_EQ(zone_of(Vec2(-25, -24), Side::Left, f, field), (ZoneCell{1, 0}));
  EXPECT_EQ(zone_of(Vec2(25, 24), Side::Right, f, field), (ZoneCell{1, 0}));
  EXPECT_EQ(zone_of(Vec2(60, 40), Side::Left, f, field), (ZoneCell{4, 4}));  // off the pitch
  EXPECT_EQ(zone_distance({1, 1}, {2, 2}), 1);
  EXPECT_EQ(zone_distance({1, 1}, {1, 3}), 2);
}

// The shipped 4-4-2 with one substitution, so each error is the only one.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = read_asset("4-4-2.json");
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

void expect_error(const std::string& text, const std::string& expected) {
  const Result<Formation> f = parse_formation(text, "my442.json");
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.error().rfind("my442.json: ", 0), 0u) << f.error();
  EXPECT_NE(f.error().find(expected), std::string::npos) << f.error();
}

TEST(Formation, ErrorsNameTheFileAndTheField) {
  expect_error("{", "(document): not valid JSON");
  expect_error("[1]", "(document): expected a JSON object");
  expect_error(edited("\"name\": \"4-4-2\"", "\"name\": 3"), "name:");
  expect_error(edited("\"columns\": 5", "\"columns\": 0"), "columns:");
  expect_error(edited("\"rows\": 5", "\"rowz\": 5"), "rows: missing");
  expect_error(edited("\"unum\": 7", "\"unum\": 12"), "players[6].unum");
  expect_error(edited("\"unum\": 7", "\"unum\": 6"), "players[6].unum: unum 6 appears twice");
  expect_error(edited("\"zone\": [2, 1]", "\"zone\": [7, 1]"), "players[6].zone: column 7");
  expect_error(edited("\"zone\": [2, 1]", "\"zone\": [2]"), "players[6].zone");
  expect_error(edited("\"home\": [-7, -10]", "\"home\": [-7, \"a\"]"), "players[6].home");
  expect_error(edited("\"home\": [-7, -10]", "\"home\": [99, -10]"),
               "players[6].home: outside the 105 x 68 pitch");
  expect_error(edited("\"home\": [-7, -10]", "\"home\": [-7, 10]"),
               "players[6].home: lies in zone [2, 3], not in its zone [2, 1]");
  expect_error(edited("\"role\": \"goalie\"", "\"role\": 1"), "players[0].role");
  expect_error(
      edited(",\n    {\"unum\": 11, \"role\": \"forward\", \"zone\": [3, 3], \"home\": [15, 8]}", ""),
      "players: expected 11 players, found 10");
}

TEST(Formation, MangledTextNeverCrashesAndNamesTheFile) {
  const std::string good = read_asset("4-4-2.json");
  std::mt19937 rng(123);
  int rejected = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string text = good;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % text.size();
      switch (rng() % 3) {
        case 0: text[at] = static_cast<char>(rng() % 256); break;
        case 1: text.erase(at, 1 + rng() % 8); break;
        default: text.resize(at); break;
      }
      if (text.empty()) text.push_back('x');
    }
    const Result<Formation> f = parse_formation(text, "fuzz.json");
    if (!f.ok()) {
      ++rejected;
      ASSERT_EQ(f.error().rfind("fuzz.json: ", 0), 0u) << f.error();
    }
  }
  EXPECT_GT(rejected, 2000);
}

}  // namespace
}  // namespace model
