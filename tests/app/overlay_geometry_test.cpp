// The geometry the arcs and gradient overlays emit, against the model's functions: what is
// drawn is what the paper says.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "app/render/field_layers.h"
#include "app/render/heatmap_inputs.h"
#include "app/view/game_loading.h"
#include "model/evaluation.h"
#include "model/visual_angle.h"
#include "scene.h"

namespace fieldlens::render {
namespace {

// Every vertex of every drawn arc, and the midpoints between them, see the goal's posts under
// the arc's angle.
void expect_arcs_see_their_angle(const std::vector<DrawnArc>& arcs, const model::FieldGeometry& field) {
  ASSERT_FALSE(arcs.empty());
  long checked = 0;
  for (const DrawnArc& arc : arcs) {
    ASSERT_GE(arc.points.size(), 2u);
    const model::GoalPosts posts = model::goal_posts(field, arc.goal_x);
    for (std::size_t i = 0; i < arc.points.size(); ++i) {
      // An arc ends at a post, where the angle is 0 by definition (model-spec, formula (2)).
      const bool at_post = (arc.points[i] - posts.first).norm() < 1e-9 || (arc.points[i] - posts.second).norm() < 1e-9;
      if (at_post) continue;
      EXPECT_NEAR(model::visual_angle(arc.points[i], posts), arc.alpha, 1e-6);
      EXPECT_LE(std::abs(arc.points[i].x()), field.pitch_length / 2 + 1e-9);
      EXPECT_LE(std::abs(arc.points[i].y()), field.pitch_width / 2 + 1e-9);
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
}

TEST(OverlayGeometry, EveryDrawnArcSeesThePostsUnderItsAngle) {
  const model::WorldState world = testing::attack_scene();
  const model::FieldGeometry field;
  const auto arcs = drawn_arcs(world, field, testing::three_types(), std::nullopt, false);
  expect_arcs_see_their_angle(arcs, field);
  bool shooter = false;
  for (const DrawnArc& a : arcs) {
    EXPECT_DOUBLE_EQ(a.goal_x, 52.5);  // left 9 attacks x = +52.5
    shooter = shooter || a.kind == ArcKind::Shooter;
  }
  EXPECT_TRUE(shooter);
}

TEST(OverlayGeometry, TheDefensiveFieldAddsTheDefendersOwnGoalArcs) {
  const model::WorldState world = testing::attack_scene();
  const model::FieldGeometry field;
  const auto arcs = drawn_arcs(world, field, testing::three_types(), std::nullopt, true);
  expect_arcs_see_their_angle(arcs, field);
  int own = 0;
  for (const DrawnArc& a : arcs)
    if (a.kind == ArcKind::OwnGoal) {
      ++own;
      EXPECT_DOUBLE_EQ(a.goal_x, 52.5);  // the right side defends the goal at +52.5
    }
  EXPECT_GT(own, 5);
}

TEST(OverlayGeometry, ArcsOfTheSampleGameRightSideAttacking) {
  const monitor::LoadResult sample = view::load_sample();
  ASSERT_FALSE(sample.timeline->empty());
  const auto params = sample.timeline->params();
  const auto arcs = drawn_arcs(sample.timeline->world(*sample.timeline->index_of(1137)), params.geometry,
                               params.player_types, model::PlayerRef{model::Side::Right, 9}, true);
  expect_arcs_see_their_angle(arcs, params.geometry);
}

TEST(OverlayGeometry, EachArrowPointsAlongTheFieldGradientAtItsBase) {
  const model::FieldGeometry field;
  for (const double spacing : {5.0, 3.0, 7.5})
    for (const model::Side side : {model::Side::Left, model::Side::Right})
      for (const double d_unit : {1.0, 4.0}) {
        const auto arrows = gradient_arrows(field, side, d_unit, spacing);
        ASSERT_GT(arrows.size(), static_cast<std::size_t>((105 / spacing - 1) * (68 / spacing - 1)));
        for (const GradientArrow& a : arrows) {
          const model::Vec2 g = model::field_gradient(a.base, field, model::own_goal_x(field, side), d_unit);
          const model::Vec2 drawn = a.tip - a.base;
          EXPECT_NEAR(drawn.norm(), 0.7 * spacing, 1e-9);
          // Same direction: unit vectors agree (cross ~ 0, dot > 0).
          const model::Vec2 u = drawn.normalized(), v = g.normalized();
          EXPECT_NEAR(u.x() * v.y() - u.y() * v.x(), 0.0, 1e-12);
          EXPECT_GT(u.dot(v), 0.0);
          EXPECT_GE(a.strength, 0.15);
          EXPECT_LE(a.strength, 1.0);
        }
      }
}

TEST(OverlayGeometry, TheArrowSpacingSetsTheGrid) {
  const model::FieldGeometry field;
  const auto coarse = gradient_arrows(field, model::Side::Left, 1.0, 10.0);
  const auto fine = gradient_arrows(field, model::Side::Left, 1.0, 2.5);
  EXPECT_EQ(coarse.size(), 10u * 6u);
  EXPECT_GT(fine.size(), 10 * coarse.size());
  // Neighbours along x are one spacing apart.
  EXPECT_NEAR(std::abs(coarse[6].base.x() - coarse[0].base.x()), 10.0, 1e-9);
}

TEST(OverlayGeometry, TheDefendingSideIsTheOneWithoutTheBall) {
  const model::WorldState world = testing::attack_scene();  // left 9 at the ball
  EXPECT_EQ(defending_side(world, std::nullopt), model::Side::Right);
  EXPECT_EQ(defending_side(world, model::PlayerRef{model::Side::Left, 9}), model::Side::Right);
}

// The overlays, the inspector and the window ask for the formations every frame: they get
// the same objects each time (the scene's own or one shared default pair), not copies.
TEST(OverlayGeometry, FormationsForPointsAtTheSceneOrOneSharedDefault) {
  if (!default_formation()) GTEST_SKIP() << "no embedded formation parses";
  const view::ViewState plain;
  const std::array<model::Formation, 2>* defaults = formations_for(plain);
  ASSERT_NE(defaults, nullptr);
  EXPECT_EQ(formations_for(view::ViewState{}), defaults);
  EXPECT_EQ((*defaults)[0].name, default_formation()->name);
  EXPECT_EQ((*defaults)[1].name, default_formation()->name);
  view::ViewState scene;
  scene.formations = std::array<model::Formation, 2>{*default_formation(), *default_formation()};
  (*scene.formations)[1].name = "scene's right";
  EXPECT_EQ(formations_for(scene), &*scene.formations);
  EXPECT_EQ(formations_for(scene)->at(1).name, "scene's right");
}

}  // namespace
}  // namespace fieldlens::render
