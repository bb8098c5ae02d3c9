// The what-if layer over a world, its undo history and the kick-off sandbox.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "model/player_state.h"
#include "model/what_if.h"
#include "model/world_decisions.h"

namespace model {
namespace {

Formation formation(const std::string& name) {
  std::ifstream in(std::string(FIELDLENS_SOURCE_DIR) + "/assets/formations/" + name + ".json");
  std::stringstream text;
  text << in.rdbuf();
  return parse_formation(text.str(), name).value();
}

WorldState base_world() {
  WorldState w;
  w.play_mode = PlayMode::PlayOn;
  w.ball.position = Vec2(3, 4);
  for (int unum : {1, 2}) {
    w.player(Side::Left, unum).state = player_state::kStand;
    w.player(Side::Left, unum).position = Vec2(-10.0 * unum, 1);
    w.player(Side::Right, unum).state = player_state::kStand;
    w.player(Side::Right, unum).position = Vec2(10.0 * unum, 1);
  }
  return w;
}

const PlayerRef kL1{Side::Left, 1}, kL2{Side::Left, 2}, kR2{Side::Right, 2}, kR5{Side::Right, 5};

TEST(WhatIf, EmptyLayerChangesNothing) {
  const WorldState base = base_world();
  EXPECT_EQ(WhatIfLayer{}.apply(base), base);
  EXPECT_TRUE(WhatIfLayer{}.empty());
}

TEST(WhatIf, MovesBallAndPlayersWithoutTouchingTheBase) {
  const WorldState base = base_world();
  WhatIfLayer layer;
  ASSERT_TRUE(layer.move_ball(Vec2(40, -2)));
  ASSERT_TRUE(layer.set_ball_velocity(Vec2(1, 0.5)));
  ASSERT_TRUE(layer.move_player(kL2, Vec2(30, 5)));
  ASSERT_TRUE(layer.set_body(kL2, 270));
  const WorldState edited = layer.apply(base);
  EXPECT_EQ(edited.ball.position, Vec2(40, -2));
  EXPECT_EQ(edited.ball.velocity, Vec2(1, 0.5));
  EXPECT_EQ(edited.player(Side::Left, 2).position, Vec2(30, 5));
  EXPECT_DOUBLE_EQ(edited.player(Side::Left, 2).body_deg, -90);  // wrapped
  EXPECT_EQ(edited.player(Side::Left, 1), base.player(Side::Left, 1));
  EXPECT_EQ(base.ball.position, Vec2(3, 4));  // the recording keeps its values
  EXPECT_EQ(base_world(), base);
  // One edit entry per player, however often it is dragged.
  layer.move_player(kL2, Vec2(31, 5));
  EXPECT_EQ(layer.players.size(), 1u);
  EXPECT_EQ(layer.apply(base).player(Side::Left, 2).position, Vec2(31, 5));
}

TEST(WhatIf, RejectsNonFiniteValuesAndBadUnums) {
  WhatIfLayer layer;
  EXPECT_FALSE(layer.move_ball(Vec2(std::nan(""), 0)));
  EXPECT_FALSE(layer.move_player(PlayerRef{Side::Left, 0}, Vec2(0, 0)));
  EXPECT_FALSE(layer.move_player(PlayerRef{Side::Left, 12}, Vec2(0, 0)));
  EXPECT_FALSE(layer.set_body(kL1, std::numeric_limits<double>::infinity()));
  Player bad;
  bad.unum = 3;
  bad.position = Vec2(std::numeric_limits<double>::infinity(), 0);
  EXPECT_FALSE(layer.add_player(bad));
  EXPECT_TRUE(layer.empty());
}

TEST(WhatIf, AddAndRemovePlayers) {
  const WorldState base = base_world();
  WhatIfLayer layer;
  Player extra;
  extra.side = Side::Right;
  extra.unum = 5;
  extra.position = Vec2(-20, 3);
  ASSERT_TRUE(layer.add_player(extra));
  ASSERT_TRUE(layer.remove_player(kR2));
  WorldState edited = layer.apply(base);
  EXPECT_TRUE(edited.player(Side::Right, 5).on_pitch());  // kStand added
  EXPECT_EQ(edited.player(Side::Right, 5).position, Vec2(-20, 3));
  EXPECT_FALSE(edited.player(Side::Right, 2).on_pitch());
  EXPECT_TRUE(base.player(Side::Right, 2).on_pitch());
  // Moving an added player edits it; removing it drops the addition.
  layer.move_player(kR5, Vec2(-21, 3));
  EXPECT_EQ(layer.apply(base).player(Side::Right, 5).position, Vec2(-21, 3));
  layer.remove_player(kR5);
  EXPECT_TRUE(layer.added.empty());
  EXPECT_FALSE(layer.apply(base).player(Side::Right, 5).on_pitch());
  // Adding the removed player back undoes the removal.
  Player back = base.player(Side::Right, 2);
  ASSERT_TRUE(layer.add_player(back));
  EXPECT_TRUE(layer.apply(base).player(Side::Right, 2).on_pitch());
}

TEST(WhatIf, IsEditedResetAndResetAll) {
  const WorldState base = base_world();
  WhatIfLayer layer;
  layer.move_ball(Vec2(0, 0));
  layer.move_player(kL1, Vec2(5, 5));
  layer.remove_player(kR2);
  EXPECT_TRUE(layer.is_edited(ObjectRef::ball()));
  EXPECT_TRUE(layer.is_edited(ObjectRef::of(kL1)));
  EXPECT_TRUE(layer.is_edited(ObjectRef::of(kR2)));
  EXPECT_FALSE(layer.is_edited(ObjectRef::of(kL2)));
  EXPECT_EQ(layer.edited_objects(),
            (std::vector<ObjectRef>{ObjectRef::ball(), ObjectRef::of(kL1), ObjectRef::of(kR2)}));

  layer.reset(ObjectRef::of(kL1));
  EXPECT_FALSE(layer.is_edited(ObjectRef::of(kL1)));
  EXPECT_EQ(layer.apply(base).player(Side::Left, 1), base.player(Side::Left, 1));
  EXPECT_TRUE(layer.is_edited(ObjectRef::ball()));
  layer.reset(ObjectRef::of(kR2));
  EXPECT_TRUE(layer.apply(base).player(Side::Right, 2).on_pitch());
  layer.reset_all();
  EXPECT_TRUE(layer.empty());
  EXPECT_EQ(layer.apply(base), base);
}

TEST(EditHistory, UndoRedoStepByStep) {
  EditHistory history;
  EXPECT_FALSE(history.can_undo());
  EXPECT_FALSE(history.undo());
  WhatIfLayer a = history.current();
  a.move_ball(Vec2(1, 1));
  EXPECT_TRUE(history.commit(a));
  WhatIfLayer b = a;
  b.move_player(kL1, Vec2(2, 2));
  EXPECT_TRUE(history.commit(b));
  EXPECT_FALSE(history.commit(b));  // no change, no step
  EXPECT_EQ(history.undo_depth(), 2u);

  ASSERT_TRUE(history.undo());
  EXPECT_EQ(history.current(), a);
  ASSERT_TRUE(history.undo());
  EXPECT_TRUE(history.current().empty());
  EXPECT_FALSE(history.undo());
  ASSERT_TRUE(history.redo());
  EXPECT_EQ(history.current(), a);

  // A new edit after an undo drops the redo list.
  WhatIfLayer c = a;
  c.remove_player(kR2);
  history.commit(c);
  EXPECT_FALSE(history.can_redo());
  ASSERT_TRUE(history.undo());
  EXPECT_EQ(history.current(), a);
}

TEST(EditHistory, IsBoundedDroppingTheOldestSteps) {
  EditHistory history(3);
  for (int i = 1; i <= 10; ++i) {
    WhatIfLayer next = history.current();
    next.move_ball(Vec2(i, 0));
    history.commit(next);
  }
  EXPECT_EQ(history.undo_depth(), 3u);
  while (history.undo()) {
  }
  // The oldest reachable state is the ball at x = 7 (three steps before 10).
  EXPECT_EQ(*history.current().ball.position, Vec2(7, 0));
}

TEST(Sandbox, KickOffWorldHasBothTeamsInTheirOwnHalf) {
  const FieldGeometry field;
  const Formation f442 = formation("4-4-2"), f433 = formation("4-3-3");
  const WorldState w = kickoff_world(f442, f433, field);
  EXPECT_EQ(w.ball.position, Vec2(0, 0));
  EXPECT_EQ(w.play_mode, PlayMode::KickOff_Left);
  for (const Player& p : w.players) {
    ASSERT_TRUE(p.on_pitch()) << side_char(p.side) << p.unum;
    EXPECT_EQ(p.is_goalie(), p.unum == 1);
    if (p.side == Side::Left)
      EXPECT_LE(p.position.x(), -1.0) << p.unum;
    else
      EXPECT_GE(p.position.x(), 1.0) << p.unum;
    EXPECT_LE(std::abs(p.position.y()), field.pitch_width / 2);
  }
  // Defenders keep their formation homes exactly (they are in the own half already).
  EXPECT_EQ(w.player(Side::Left, 3).position, home_position(3, Side::Left, f442, field));
  EXPECT_EQ(w.player(Side::Right, 3).position, home_position(3, Side::Right, f433, field));
  // The sandbox is a world the model decides on: the left side kicks off.
  const WorldDecisions d = decide_all(w, field, {}, {f442, f433}, ModelParams{});
  ASSERT_TRUE(d.possession.side.has_value());
  EXPECT_EQ(*d.possession.side, Side::Left);
  EXPECT_EQ(d.players.size(), 22u);
}

}  // namespace
}  // namespace model
