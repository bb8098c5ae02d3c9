// The decide JSON on every show of the full game1 log: a decision for every on-pitch player
// and values that agree with the model's functions evaluated directly.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "app/cli/decision_json.h"
#include "app/scene/embedded_formations.h"
#include "model/evaluation.h"
#include "model/kick_ability.h"
#include "model/shot_evaluation.h"
#include "model/visual_angle.h"
#include "model/world_decisions.h"
#include "monitor/rcg_reader.h"

namespace {

namespace fs = std::filesystem;
const fs::path kGame1 = fs::path(FIELDLENS_FIXTURES_DIR) / "game1_v6.rcg.gz";

TEST(DecideOnGame1, EveryShowEveryPlayerAgreesWithTheModelFunctions) {
  if (!fs::exists(kGame1)) GTEST_SKIP() << "fixture missing: " << kGame1;
  const monitor::LoadResult r = monitor::load_rcg_file(kGame1.string());
  ASSERT_FALSE(r.error) << r.error->message;
  const monitor::Timeline& t = *r.timeline;
  ASSERT_EQ(t.size(), 8927u);
  const monitor::GameParams gp = t.params();
  const model::FieldGeometry& field = gp.geometry;
  const std::array<model::Formation, 2> formations = {
      fieldlens::scene::embedded_formation("4-4-2").value(),
      fieldlens::scene::embedded_formation("4-3-3").value()};
  const model::ModelParams params;
  const std::set<std::string> holder_actions = {"shoot", "pass", "dribble", "hold"};
  const std::set<std::string> defender_actions = {"trace", "gradient", "home"};

  std::size_t players_checked = 0, with_holder = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const model::WorldState w = t.world(i);
    const model::WorldDecisions d = model::decide_all(w, field, gp.player_types, formations, params);
    const nlohmann::json out = fieldlens::cli::decisions_to_json(w, d, field, gp.player_types, params);
    std::size_t on_pitch = 0;
    for (const auto& p : w.players) on_pitch += p.on_pitch();
    ASSERT_EQ(out["players"].size(), d.possession.side ? on_pitch : 0u) << "show " << i;
    if (!d.possession.side) continue;
    ASSERT_TRUE(out["ball_holder"].is_object()) << "show " << i;
    ++with_holder;
    const model::Side attacking = *d.possession.side;
    for (const auto& j : out["players"]) {
      const model::Side side = j["side"] == "l" ? model::Side::Left : model::Side::Right;
      const model::Player& p = w.player(side, j["unum"].get<int>());
      const std::string where = "show " + std::to_string(i) + " " + j["side"].get<std::string>() +
                                std::to_string(p.unum);
      ASSERT_TRUE(p.on_pitch()) << where;
      const std::string decision = j["decision"];
      if (side != attacking)
        EXPECT_TRUE(defender_actions.count(decision)) << where << " " << decision;
      else if (out["ball_holder"]["unum"] == p.unum)
        EXPECT_TRUE(holder_actions.count(decision)) << where << " " << decision;
      else
        EXPECT_EQ(decision, "support") << where;

      // Recomputed from model/evaluation.h and visual_angle.h, not through ShotEvaluation.
      const double goal_x = model::attacked_goal_x(field, side);
      const double dd = model::goal_line_distance(p.position.x(), goal_x, params.d_unit);
      const double alpha = model::visual_angle(p.position, model::goal_posts(field, goal_x));
      const model::KickAbility k = model::kick_ability(p.type_id, gp.player_types, params);
      const std::vector<model::Vec2> opponents = model::on_pitch_positions(w, model::opponent(side));
      const int xi = model::interference(p.position, model::goal_posts(field, goal_x), opponents,
                                         params).xi();
      const double s = model::shooting_success(dd, alpha, k.f, k.f_max, xi);
      const double own_x = model::own_goal_x(field, side);
      const double def = model::defensive(
          model::goal_line_distance(p.position.x(), own_x, params.d_unit),
          model::visual_angle(p.position, model::goal_posts(field, own_x)));
      EXPECT_DOUBLE_EQ(j["x"].get<double>(), p.position.x()) << where;
      EXPECT_DOUBLE_EQ(j["d"].get<double>(), dd) << where;
      EXPECT_DOUBLE_EQ(j["alpha"].get<double>(), alpha) << where;
      EXPECT_EQ(j["xi"].get<int>(), xi) << where;
      EXPECT_DOUBLE_EQ(j["f"].get<double>(), k.f) << where;
      EXPECT_DOUBLE_EQ(j["fmax"].get<double>(), k.f_max) << where;
      EXPECT_DOUBLE_EQ(j["shooting_success"].get<double>(), s) << where;
      EXPECT_DOUBLE_EQ(j["defensive"].get<double>(), def) << where;
      EXPECT_FALSE(j["reason"].get<std::string>().empty()) << where;
      ++players_checked;
      if (::testing::Test::HasFailure()) return;  // one broken show is enough to read
    }
  }
  EXPECT_GT(with_holder, t.size() / 2);
  EXPECT_GT(players_checked, 100000u);
}

}  // namespace
