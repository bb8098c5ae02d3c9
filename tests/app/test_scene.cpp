// What-if scene files: save -> load round-trips exactly, errors name the file and the JSON
// path, corrupt text never crashes, every shipped scene loads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "app/scene/embedded_formations.h"
#include "app/scene/scene_file.h"
#include "model/player_state.h"
#include "monitor/rcg_reader.h"

namespace fieldlens::scene {
namespace {

namespace fs = std::filesystem;
using model::PlayerRef;
using model::Side;
using model::Vec2;

Scene edited_sandbox() {
  Scene s = sandbox_scene("4-4-2", "4-3-3");
  s.what_if.move_ball(Vec2(12.25, -3.5));
  s.what_if.set_ball_velocity(Vec2(0.5, 0.1));
  s.what_if.move_player(PlayerRef{Side::Left, 9}, Vec2(30.1, 4.7));
  s.what_if.set_body(PlayerRef{Side::Left, 9}, 37.5);
  s.what_if.remove_player(PlayerRef{Side::Right, 4});
  model::Player extra = s.world.player(Side::Right, 4);
  extra.unum = 4;
  extra.position = Vec2(-1.0 / 3.0, 0.1);  // not a short decimal: exactness of doubles
  extra.type_id = 3;
  s.what_if.add_player(extra);
  s.what_if.remove_player(PlayerRef{Side::Left, 11});
  s.params.shoot_threshold = 0.45;
  s.params.d_unit = 2;
  s.params.kick_override = model::KickAbility{0.8, 1.2};
  s.selection = model::ObjectRef::of(PlayerRef{Side::Left, 9});
  s.player_types.resize(2);
  s.player_types[1].id = 1;
  s.player_types[1].kick_power_rate = 0.0271;
  s.world.teams[0].name = "HELIOS";
  s.world.teams[1].penalties = model::PenaltyScore{2, 1};
  s.world.player(Side::Left, 2).point_to = Vec2(3, 4);
  s.world.player(Side::Left, 2).attention_to = PlayerRef{Side::Right, 7};
  s.world.player(Side::Left, 2).counters[3] = 17;
  return s;
}

TEST(SceneFile, SandboxHasBothTeamsAndNoEdits) {
  const Scene s = sandbox_scene();
  EXPECT_EQ(s.source.kind, "sandbox");
  int on_pitch = 0;
  for (const auto& p : s.world.players) on_pitch += p.on_pitch();
  EXPECT_EQ(on_pitch, 22);
  EXPECT_TRUE(s.what_if.empty());
  EXPECT_EQ(embedded_formation_names().size(), 2u);
}

TEST(SceneFile, SaveLoadRoundTripsExactly) {
  const Scene s = edited_sandbox();
  const std::string text = scene_to_text(s);
  const auto loaded = scene_from_text(text, "edited.json");
  ASSERT_TRUE(loaded) << loaded.error();
  EXPECT_EQ(*loaded, s);
  EXPECT_EQ(scene_to_text(*loaded), text);
  // The edits are kept apart from the base world, and apply to it.
  EXPECT_EQ(loaded->world.ball.position, Vec2(0, 0));
  EXPECT_EQ(loaded->edited_world().ball.position, Vec2(12.25, -3.5));
  EXPECT_FALSE(loaded->edited_world().player(Side::Left, 11).on_pitch());
  EXPECT_EQ(loaded->edited_world().player(Side::Right, 4).position.x(), -1.0 / 3.0);
}

TEST(SceneFile, SaveAndLoadFiles) {
  const Scene s = edited_sandbox();
  const fs::path path = fs::path(FIELDLENS_TEST_OUTPUT_DIR) / "scene_round_trip.json";
  ASSERT_EQ(save_scene_file(s, path.string()), "");
  const auto loaded = load_scene_file(path.string());
  ASSERT_TRUE(loaded) << loaded.error();
  EXPECT_EQ(*loaded, s);
  const auto missing = load_scene_file("/nonexistent/dir/x.json");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().find("/nonexistent/dir/x.json"), std::string::npos);
  EXPECT_NE(save_scene_file(s, "/nonexistent/dir/x.json"), "");
}

TEST(SceneFile, WorldsFromTheRealLogRoundTrip) {
  const fs::path log = fs::path(FIELDLENS_FIXTURES_DIR) / "game4_short_v6.rcg.gz";
  if (!fs::exists(log)) GTEST_SKIP() << "fixture missing: " << log;
  const monitor::LoadResult r = monitor::load_rcg_file(log.string());
  ASSERT_FALSE(r.timeline->empty());
  const monitor::GameParams params = r.timeline->params();
  for (std::size_t i = 0; i < r.timeline->size(); i += 97) {
    Scene s;
    s.source = {"log", log.string(), r.timeline->key(i).cycle, r.timeline->key(i).sub_step};
    s.world = r.timeline->world(i);
    s.field = params.geometry;
    s.player_types = params.player_types;
    const auto loaded = scene_from_text(scene_to_text(s), "log.json");
    ASSERT_TRUE(loaded) << loaded.error();
    EXPECT_EQ(*loaded, s) << "show " << i;
  }
}

struct BadCase {
  const char* what;
  std::string text;
  std::string error;  // the part after "bad.json: "
};

std::string with_player_x(const std::string& value) {
  return R"({"fieldlens_scene": 1, "world": {"ball": {"x": 0, "y": 0}, "players": [
    {"side": "l", "unum": 1, "x": 1, "y": 2}, {"side": "l", "unum": 2, "x": 1, "y": 2},
    {"side": "l", "unum": 3, "x": 1, "y": 2}, {"side": "l", "unum": 4, "x": )" +
         value + R"(, "y": 2}]}})";
}

TEST(SceneFile, ErrorsNameTheFileAndTheJsonPath) {
  const std::string ok_world = R"("world": {"ball": {"x": 0, "y": 0}, "players": []})";
  const std::vector<BadCase> cases = {
      {"string x", with_player_x("\"1\""), "world.players[3].x: expected a number"},
      {"null x", with_player_x("null"), "world.players[3].x: missing"},
      {"no version", "{" + ok_world + "}", "fieldlens_scene: missing"},
      {"newer version", R"({"fieldlens_scene": 99, )" + ok_world + "}",
       "fieldlens_scene: version 99 is newer than this fieldlens (1)"},
      {"no world", R"({"fieldlens_scene": 1})", "world: missing"},
      {"array top", "[1, 2]", "(top level): expected an object"},
      {"bad side",
       R"({"fieldlens_scene": 1, "world": {"ball": {"x": 0, "y": 0}, "players": [{"side": "x", "unum": 1, "x": 0, "y": 0}]}})",
       "world.players[0].side: expected \"l\" or \"r\", got \"x\""},
      {"unum 12",
       R"({"fieldlens_scene": 1, "world": {"ball": {"x": 0, "y": 0}, "players": [{"side": "l", "unum": 12, "x": 0, "y": 0}]}})",
       "world.players[0].unum: expected an integer in 1..11, got 12"},
      {"twice",
       R"({"fieldlens_scene": 1, "world": {"ball": {"x": 0, "y": 0}, "players": [{"side": "l", "unum": 1, "x": 0, "y": 0}, {"side": "l", "unum": 1, "x": 0, "y": 0}]}})",
       "world.players[1]: player l 1 appears twice"},
      {"play mode", R"({"fieldlens_scene": 1, "world": {"play_mode": "tea_time", "ball": {"x": 0, "y": 0}, "players": []}})",
       "world.play_mode: unknown play mode \"tea_time\""},
      {"formation", R"({"fieldlens_scene": 1, )" + ok_world + R"(, "formations": {"l": "2-3-5"}})",
       "formations.l: unknown formation '2-3-5' (known: 4-3-3, 4-4-2)"},
      {"d_unit", R"({"fieldlens_scene": 1, )" + ok_world + R"(, "params": {"d_unit": 0}})",
       "params.d_unit: expected a number > 0"},
      {"half an edit", R"({"fieldlens_scene": 1, )" + ok_world + R"(, "what_if": {"players": [{"side": "r", "unum": 3, "x": 4}]}})",
       "what_if.players[0].y: missing (x is given)"},
      {"selection", R"({"fieldlens_scene": 1, )" + ok_world + R"(, "selection": "goal"})",
       "selection: expected \"ball\", {side, unum} or null"},
      {"source kind", R"({"fieldlens_scene": 1, )" + ok_world + R"(, "source": {"kind": "dream"}})",
       "source.kind: expected \"log\", \"sandbox\" or \"sample\", got \"dream\""},
  };
  for (const BadCase& c : cases) {
    const auto r = scene_from_text(c.text, "bad.json");
    ASSERT_FALSE(r) << c.what;
    EXPECT_EQ(r.error(), "bad.json: " + c.error) << c.what;
  }
  for (const std::string& text : {std::string("{\"fieldlens_scene\": 1,"), with_player_x("1e999")}) {
    const auto not_json = scene_from_text(text, "cut.json");
    ASSERT_FALSE(not_json);
    EXPECT_EQ(not_json.error().rfind("cut.json: not JSON", 0), 0u) << not_json.error();
  }
}

TEST(SceneFile, CorruptTextNeverCrashesAndNamesTheFile) {
  const std::string good = scene_to_text(edited_sandbox());
  std::mt19937 rng(20040705);
  const std::string junk = "{}[]\",:0123456789.-eEtrufalsn \n\\";
  int loaded = 0, rejected = 0;
  for (int round = 0; round < 1500; ++round) {
    std::string text = good;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % text.size();
      switch (rng() % 4) {
        case 0: text[at] = junk[rng() % junk.size()]; break;
        case 1: text.erase(at, 1 + rng() % 12); break;
        case 2: text = text.substr(0, at) + junk[rng() % junk.size()] + text.substr(at); break;
        default: text.resize(at); break;
      }
      if (text.empty()) text.push_back('{');
    }
    const auto r = scene_from_text(text, "mangled.json");
    if (r) {
      ++loaded;
      // What loads is a scene the writer can write again.
      EXPECT_TRUE(scene_from_text(scene_to_text(*r), "again.json"));
    } else {
      ++rejected;
      EXPECT_EQ(r.error().rfind("mangled.json: ", 0), 0u) << r.error();
    }
  }
  EXPECT_GT(rejected, 0);
  EXPECT_EQ(loaded + rejected, 1500);
}

TEST(SceneFile, ShippedScenesLoadWithAnExpectation) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(FIELDLENS_SOURCE_DIR) / "tests/scenes")) {
    if (entry.path().extension() != ".json") continue;
    const auto s = load_scene_file(entry.path().string());
    ASSERT_TRUE(s) << s.error();
    EXPECT_TRUE(s->expect.is_object()) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 9);
}

}  // namespace
}  // namespace fieldlens::scene
