// Possession, the ball holder and each decision branch on hand-built scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "model/decision_text.h"
#include "model/kick_ability.h"
#include "model/world_decisions.h"

namespace model {
namespace {

const FieldGeometry kField;

Formation formation_442() {
  std::ifstream in(std::string(FIELDLENS_SOURCE_DIR) + "/assets/formations/4-4-2.json");
  std::stringstream text;
  text << in.rdbuf();
  return parse_formation(text.str(), "4-4-2.json").value();
}

// A world in play_on with only the players placed here on the pitch.
struct Scene {
  WorldState world;
  Scene() { world.play_mode = PlayMode::PlayOn; }
  Player& put(Side side, int unum, double x, double y, double face_deg = 0) {
    Player& p = world.player(side, unum);
    p.state = player_state::kStand;
    p.position = Vec2(x, y);
    p.body_deg = face_deg;
    return p;
  }
  Scene& ball(double x, double y) {
    world.ball.position = Vec2(x, y);
    return *this;
  }
};

TEST(Possession, DeadBallModesNameTheRestartingSide) {
  Scene s;
  s.put(Side::Left, 1, 0, 0);
  s.put(Side::Right, 1, 30, 0);
  s.ball(1, 0);  // the left player is nearest
  const std::vector<std::pair<PlayMode, Side>> cases = {
      {PlayMode::KickOff_Right, Side::Right},     {PlayMode::KickIn_Right, Side::Right},
      {PlayMode::FreeKick_Right, Side::Right},    {PlayMode::IndFreeKick_Right, Side::Right},
      {PlayMode::CornerKick_Right, Side::Right},  {PlayMode::GoalKick_Right, Side::Right},
      {PlayMode::PenaltyKick_Right, Side::Right}, {PlayMode::PenaltySetup_Right, Side::Right},
      {PlayMode::PenaltyReady_Right, Side::Right}, {PlayMode::PenaltyTaken_Right, Side::Right},
      // modes naming the offender or the scorer: the other side
      {PlayMode::Foul_Charge_Left, Side::Right},  {PlayMode::Foul_Push_Left, Side::Right},
      {PlayMode::OffSide_Left, Side::Right},      {PlayMode::Back_Pass_Left, Side::Right},
      {PlayMode::Free_Kick_Fault_Left, Side::Right}, {PlayMode::CatchFault_Left, Side::Right},
      {PlayMode::Illegal_Defense_Left, Side::Right}, {PlayMode::AfterGoal_Left, Side::Right},
      {PlayMode::Foul_MultipleAttacker_Left, Side::Right},
      {PlayMode::Foul_BallOut_Left, Side::Right},
      // the nearest player
      {PlayMode::PlayOn, Side::Left}, {PlayMode::DropBall, Side::Left},
      {PlayMode::BeforeKickOff, Side::Left}, {PlayMode::PenaltyMiss_Right, Side::Left},
  };
  for (const auto& [mode, side] : cases) {
    s.world.play_mode = mode;
    const Possession p = possession(s.world);
    ASSERT_TRUE(p.side.has_value()) << play_mode_name(mode);
    EXPECT_EQ(*p.side, side) << play_mode_name(mode);
  }
  s.world.play_mode = PlayMode::KickIn_Left;
  EXPECT_EQ(possession(s.world).rule, PossessionRule::Restart);
  s.world.play_mode = PlayMode::Foul_Charge_Right;
  EXPECT_EQ(*possession(s.world).side, Side::Left);
  EXPECT_EQ(possession(s.world).rule, PossessionRule::OffenderMode);
}

TEST(Possession, NearestPlayerTieGoesToTheLastKicker) {
  Scene s;
  s.put(Side::Left, 1, -1, 0);
  s.put(Side::Right, 1, 1, 0);
  s.ball(0, 0);
  EXPECT_EQ(*possession(s.world, Side::Right).side, Side::Right);
  EXPECT_EQ(*possession(s.world, Side::Left).side, Side::Left);
  s.ball(0.1, 0);
  EXPECT_EQ(*possession(s.world, Side::Left).side, Side::Right);
  EXPECT_FALSE(possession(WorldState{}).side.has_value());  // nobody on the pitch
}

TEST(BallHolder, NearestOfTheSideAndKickableDistance) {
  Scene s;
  s.put(Side::Left, 7, 0, 0);
  s.put(Side::Left, 9, 3, 0);
  s.ball(1.0, 0);
  const auto h = ball_holder(s.world, Side::Left, kField, {});
  ASSERT_TRUE(h);
  EXPECT_EQ(h->player.unum, 7);
  EXPECT_NEAR(h->kickable_distance, 0.3 + 0.085 + 0.7, 1e-12);
  EXPECT_TRUE(h->can_kick);
  s.ball(1.2, 0);
  EXPECT_FALSE(ball_holder(s.world, Side::Left, kField, {})->can_kick);
}

OffensiveDecision holder_decision(const Scene& s, const ModelParams& params = {}) {
  const auto h = ball_holder(s.world, *possession(s.world).side, kField, {});
  return offensive_decision(s.world, *h, kField, {}, params);
}

TEST(Offense, ShootsOnTheGoalLine) {
  Scene s;
  s.put(Side::Left, 9, 52, 0).type_id = 0;
  s.put(Side::Right, 1, 52, 20);
  s.ball(52, 0.3);
  const OffensiveDecision d = holder_decision(s);
  EXPECT_EQ(d.action, OffensiveAction::Shoot);
  EXPECT_GE(d.own.s, 0.6);
  EXPECT_EQ(d.target, Vec2(52.5, 0));
  EXPECT_NE(explain(d).find(">= threshold 0.6: shoot"), std::string::npos) << explain(d);
}

TEST(Offense, PassesToABetterTrustedTeammateWhoSeesAnOpponent) {
  Scene s;
  s.put(Side::Left, 6, 0, 0);
  s.put(Side::Left, 9, 30, 5, 0);  // faces +x: sees the right player at (45, 5)
  s.put(Side::Left, 8, 25, -5, 180);  // better than the holder too, but looks away
  s.put(Side::Right, 2, 45, 5);
  s.ball(0.5, 0);
  const OffensiveDecision d = holder_decision(s);
  ASSERT_EQ(d.action, OffensiveAction::Pass) << explain(d);
  EXPECT_EQ(d.passes[*d.chosen_pass].teammate.unum, 9);
  EXPECT_EQ(d.target, Vec2(30, 5));
  ASSERT_EQ(d.passes.size(), 2u);
  const PassCandidate& eight = d.passes[0];
  EXPECT_EQ(eight.teammate.unum, 8);
  EXPECT_TRUE(eight.better);
  EXPECT_TRUE(eight.trusted);
  EXPECT_FALSE(eight.sees_opponent);
  EXPECT_NE(explain(d).find("pass to 9"), std::string::npos) << explain(d);
}

TEST(Offense, NoPassToAnUntrustedTeammateDribblesInstead) {
  Scene s;
  s.put(Side::Left, 6, -20, 0);
  s.put(Side::Left, 9, 35, 0);  // 55 m away: Believe 1/3025 < 1/2500
  s.put(Side::Right, 2, 45, 0);
  s.ball(-19.5, 0);
  const OffensiveDecision d = holder_decision(s);
  ASSERT_EQ(d.passes.size(), 1u);
  EXPECT_TRUE(d.passes[0].better);
  EXPECT_TRUE(d.passes[0].sees_opponent);
  EXPECT_FALSE(d.passes[0].trusted);
  EXPECT_FALSE(d.chosen_pass);
  ASSERT_EQ(d.action, OffensiveAction::Dribble);
  // The best of 16 directions, 5 m, is straight at the goal.
  EXPECT_TRUE(d.target.isApprox(Vec2(-15, 0)));
  EXPECT_GT(d.dribbles[*d.chosen_dribble].shot.s, d.own.s);
  const std::string why = explain(d);
  EXPECT_NE(why.find("Believe 0.000331 < 0.0004"), std::string::npos) << why;
  EXPECT_NE(why.find(": dribble"), std::string::npos) << why;

  // Trusting every distance, the pass is on.
  ModelParams params;
  params.trust_threshold = 0;
  EXPECT_EQ(holder_decision(s, params).action, OffensiveAction::Pass);
}

TEST(Offense, HoldsWhenNoDribblePointBeatsItsOwnS) {
  Scene s;
  s.put(Side::Left, 6, -20, 0);
  s.ball(-19.5, 0);
  ModelParams params;
  params.dribble_radius = 200;  // every candidate off the pitch
  const OffensiveDecision d = holder_decision(s, params);
  EXPECT_EQ(d.action, OffensiveAction::Hold);
  EXPECT_EQ(d.dribbles.size(), 16u);
  EXPECT_EQ(d.target, Vec2(-20, 0));
  EXPECT_NE(explain(d).find("no teammate has a higher S"), std::string::npos) << explain(d);
  EXPECT_NE(explain(d).find(": hold"), std::string::npos);
}

TEST(Offense, PassReasonText) {
  OffensiveDecision d;
  d.action = OffensiveAction::Pass;
  d.own.s = 0.031;
  d.trust_threshold = 1.0 / 2500;
  PassCandidate c;
  c.teammate = {Side::Left, 9};
  c.shot.s = 0.048;
  c.believe = 0.0016;
  d.passes.push_back(c);
  d.chosen_pass = 0;
  EXPECT_EQ(explain(d),
            "S 0.031 < threshold 0.6; teammate 9 has S 0.048 and Believe 0.0016 >= 0.0004: "
            "pass to 9");
}

// Left attacks; the holder (left 10) stands at `holder`; right defends with a 4-4-2 whose
// zones are the left's turned by 180 degrees.
DefensiveDecision defend(const Vec2& holder, int unum, double x, double y) {
  Scene s;
  s.put(Side::Left, 10, holder.x(), holder.y());
  s.ball(holder.x() + 0.5, holder.y());
  const Player& me = s.put(Side::Right, unum, x, y);
  const auto h = ball_holder(s.world, Side::Left, kField, {});
  return defensive_decision(s.world, me, h, formation_442(), kField, ModelParams{});
}

TEST(Defense, TracesWhenTheHolderIsInTheMainArea) {
  // Right 2's main area [1,0] is x in (10.5, 31.5], y in (20.4, 34] on the field.
  const DefensiveDecision d = defend(Vec2(20, 25), 2, 25, 24);
  EXPECT_EQ(d.action, DefensiveAction::Trace);
  EXPECT_EQ(d.holder_zone_distance, 0);
  EXPECT_EQ(d.target, Vec2(20.5, 25));
  EXPECT_NE(explain(d).find("our main area: trace"), std::string::npos) << explain(d);
}

TEST(Defense, TracesWhenTheHolderIsInAnAssistantArea) {
  const DefensiveDecision d = defend(Vec2(20, 25), 3, 27, 10);  // zone [1,1]
  EXPECT_EQ(d.action, DefensiveAction::Trace);
  EXPECT_EQ(d.holder_zone_distance, 1);
  EXPECT_NE(explain(d).find("8-connected"), std::string::npos) << explain(d);
}

TEST(Defense, MovesAlongTheGradientWhenTheOpponentAttacks) {
  const DefensiveDecision d = defend(Vec2(20, 25), 4, 27, -10);  // zone [1,3]: 3 rows away
  EXPECT_EQ(d.action, DefensiveAction::Gradient);
  EXPECT_TRUE(d.opponent_attacking);
  EXPECT_GT(d.gradient.x(), 0);  // towards its own goal at +52.5
  EXPECT_NEAR((d.target - d.position).norm(), 1.0, 1e-12);
  EXPECT_TRUE((d.target - d.position).normalized().isApprox(d.gradient.normalized()));
  EXPECT_NE(explain(d).find("move along grad D"), std::string::npos) << explain(d);
}

TEST(Defense, GoesHomeOtherwise) {
  // Ball in the left half: the left side is not attacking the right's goal.
  const DefensiveDecision d = defend(Vec2(-20, 25), 2, 0, 0);
  EXPECT_EQ(d.action, DefensiveAction::Home);
  EXPECT_FALSE(d.opponent_attacking);
  EXPECT_TRUE(d.target.isApprox(Vec2(25, 24)));
  // ... while right 10 (zone [3,1]) is 8-connected to the holder's [3,0].
  EXPECT_EQ(defend(Vec2(-20, 25), 10, -15, 8).action, DefensiveAction::Trace);
}

TEST(ViewCone, FaceIsBodyPlusNeckAndWrapsAround) {
  Scene s;
  Player& viewer = s.put(Side::Left, 9, 0, 0, 170);
  s.put(Side::Right, 4, -10, -1.8);  // direction about -169.8 deg: 20 deg from the face
  EXPECT_TRUE(sees_an_opponent(viewer, s.world));
  viewer.view_width_deg = 30;  // half-width 15 deg
  EXPECT_FALSE(sees_an_opponent(viewer, s.world));
  viewer.neck_deg = 15;  // face 185 = -175 deg: 5 deg away
  EXPECT_TRUE(sees_an_opponent(viewer, s.world));
  s.world.player(Side::Right, 4).state = 0;  // off the pitch: not seen
  EXPECT_FALSE(sees_an_opponent(viewer, s.world));
}

TEST(KickAbility, FromPlayerTypesUnknownTypeGetsFMax) {
  PlayerTypes types(3);
  const double rates[] = {0.025, 0.026, 0.027};
  for (int i = 0; i < 3; ++i) {
    types[i].id = i;
    types[i].kick_power_rate = rates[i];
  }
  const ModelParams params;
  EXPECT_EQ(kick_ability(1, types, params), (KickAbility{0.026, 0.027}));
  EXPECT_EQ(kick_ability(17, types, params), (KickAbility{0.027, 0.027}));
  EXPECT_EQ(kick_ability(0, {}, params).f_max, 0.027);  // no types: the default type
  ModelParams overridden;
  overridden.kick_override = KickAbility{0.3, 0.9};
  EXPECT_EQ(kick_ability(1, types, overridden), (KickAbility{0.3, 0.9}));
}

TEST(DecideAll, OneDecisionPerOnPitchPlayer) {
  Scene s;
  s.put(Side::Left, 6, 0, 0);
  s.put(Side::Left, 9, 30, 5);
  s.put(Side::Right, 2, 45, 5);
  s.put(Side::Right, 7, -10, 0);
  s.ball(0.5, 0);
  const Formation f = formation_442();
  const WorldDecisions all = decide_all(s.world, kField, {}, {f, f}, ModelParams{});
  ASSERT_EQ(all.players.size(), 4u);
  EXPECT_EQ(*all.possession.side, Side::Left);
  EXPECT_EQ(all.holder->player.unum, 6);
  const PlayerDecision* holder = all.find({Side::Left, 6});
  ASSERT_TRUE(holder && holder->offense);
  EXPECT_EQ(holder->role, DecisionRole::Holder);
  const PlayerDecision* support = all.find({Side::Left, 9});
  ASSERT_TRUE(support && support->support);
  EXPECT_EQ(support->role, DecisionRole::Support);
  EXPECT_GT(support->support->s, holder->offense->own.s);
  for (const int unum : {2, 7}) {
    const PlayerDecision* d = all.find({Side::Right, unum});
    ASSERT_TRUE(d && d->defense);
    EXPECT_EQ(d->role, DecisionRole::Defender);
  }
  EXPECT_EQ(all.find({Side::Right, 5}), nullptr);
  EXPECT_NE(explain(*support).find("support: S"), std::string::npos);
}

TEST(DecideAll, NonFiniteCoordinatesFromABrokenShowDoNotCrash) {
  Scene s;
  const double nan = std::nan("");
  s.put(Side::Left, 6, nan, 0);
  s.put(Side::Left, 7, 10, 0);
  s.put(Side::Right, 2, INFINITY, -INFINITY);
  s.put(Side::Right, 3, 20, 5);
  s.ball(nan, nan);
  const Formation f = formation_442();
  const WorldDecisions all = decide_all(s.world, kField, {}, {f, f}, ModelParams{});
  EXPECT_EQ(all.players.size(), 4u);
  for (const PlayerDecision& d : all.players) EXPECT_FALSE(explain(d).empty());
}

TEST(DecideAll, KickOverrideReplacesF) {
  Scene s;
  s.put(Side::Left, 6, 40, 0).type_id = 3;
  s.ball(40.5, 0);
  PlayerTypes types(4);
  for (int i = 0; i < 4; ++i) {
    types[i].id = i;
    types[i].kick_power_rate = 0.020 + 0.002 * i;
  }
  ModelParams params;
  const Formation f = formation_442();
  const auto s1 = decide_all(s.world, kField, types, {f, f}, params).players[0].offense->own;
  EXPECT_DOUBLE_EQ(s1.kick.f, 0.026);
  EXPECT_DOUBLE_EQ(s1.kick.f_max, 0.026);
  params.kick_override = KickAbility{0.5, 1.0};
  const auto s2 = decide_all(s.world, kField, types, {f, f}, params).players[0].offense->own;
  EXPECT_LT(s2.s, s1.s);
}

}  // namespace
}  // namespace model
