// decide_all and the grid on every show of a real rcssserver game log: no crash, a decision
// for every on-pitch player, finite values in range, and grid == oracle on a real scene.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "model/decision_text.h"
#include "model/shooting_grid.h"
#include "model/world_decisions.h"
#include "monitor/rcg_reader.h"

namespace model {
namespace {

const std::string kLog = std::string(FIELDLENS_FIXTURES_DIR) + "/game4_short_v6.rcg.gz";

Formation formation(const std::string& name) {
  std::ifstream in(std::string(FIELDLENS_SOURCE_DIR) + "/assets/formations/" + name);
  std::stringstream text;
  text << in.rdbuf();
  return parse_formation(text.str(), name).value();
}

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

TEST(RealGame, EveryShowGetsADecisionPerOnPitchPlayer) {
  if (!std::filesystem::exists(kLog)) GTEST_SKIP() << "fixture missing: " << kLog;
  const monitor::LoadResult loaded = monitor::load_rcg_file(kLog);
  ASSERT_TRUE(loaded.timeline);
  const monitor::Timeline& timeline = *loaded.timeline;
  ASSERT_GT(timeline.size(), 100u);
  const monitor::GameParams params = timeline.params();
  const std::array<Formation, 2> formations = {formation("4-4-2.json"), formation("4-3-3.json")};
  const ModelParams model_params;
  std::map<std::string, int> actions;

  for (std::size_t i = 0; i < timeline.size(); ++i) {
    const WorldState world = timeline.world(i);
    const WorldDecisions all =
        decide_all(world, params.geometry, params.player_types, formations, model_params);
    int on_pitch = 0;
    for (const Player& p : world.players) on_pitch += p.on_pitch();
    ASSERT_EQ(static_cast<int>(all.players.size()), on_pitch) << "show " << i;
    if (on_pitch == 0) continue;
    ASSERT_TRUE(all.possession.side) << "show " << i;
    ASSERT_TRUE(all.holder) << "show " << i;
    for (const PlayerDecision& d : all.players) {
      ASSERT_FALSE(explain(d).empty());
      if (d.offense) {
        ASSERT_GE(d.offense->own.s, 0.0);
        ASSERT_LE(d.offense->own.s, 1.0);
        ASSERT_TRUE(finite(d.offense->target)) << explain(d);
        ++actions[std::string(action_name(d.offense->action))];
      }
      if (d.defense) {
        ASSERT_TRUE(std::isfinite(d.defense->defensive));
        ASSERT_TRUE(finite(d.defense->gradient)) << explain(d);
        ASSERT_TRUE(finite(d.defense->target)) << explain(d);
        ++actions[std::string(action_name(d.defense->action))];
      }
      if (d.support) {
        ASSERT_TRUE(std::isfinite(d.support->s));
      }
    }
  }
  // A real game has every kind of defensive move and at least passes and dribbles.
  for (const char* a : {"trace", "gradient", "home", "pass", "dribble"})
    EXPECT_GT(actions[a], 0) << a;
  for (const auto& [name, count] : actions) std::printf("  %-9s %d\n", name.c_str(), count);
}

TEST(RealGame, GridEqualsTheOracleOnARealScene) {
  if (!std::filesystem::exists(kLog)) GTEST_SKIP() << "fixture missing: " << kLog;
  const monitor::LoadResult loaded = monitor::load_rcg_file(kLog);
  ASSERT_GT(loaded.timeline->size(), 150u);
  const WorldState world = loaded.timeline->world(150);
  const monitor::GameParams params = loaded.timeline->params();
  const GridSpec spec = pitch_grid(params.geometry, 525, 340);
  for (const Side side : {Side::Left, Side::Right}) {
    const ShooterContext ctx = shooter_context(world, side, 9, params.player_types, {});
    ShootingGrid grid(spec);
    grid.evaluate_shooting(params.geometry, ctx);
    const ReferenceGrid ref = shooting_grid_reference(spec, params.geometry, ctx);
    EXPECT_EQ((grid.xi() != ref.xi).count(), 0);
    EXPECT_LE((grid.shooting().cast<double>() - ref.shooting).abs().maxCoeff(), 1e-5);
  }
}

}  // namespace
}  // namespace model
