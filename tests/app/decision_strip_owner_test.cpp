// The decision strip's owner: a new series whenever the timeline or any model parameter of the
// view changes (not only d_unit), none while nothing changed, and the series computed with the
// view's parameters.
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "app/view/decision_strip_owner.h"
#include "app/view/game_loading.h"
#include "scene.h"
#include "test_support.h"

namespace fieldlens {
namespace {


class DecisionStripOwner : public ::testing::Test {
 protected:
  std::shared_ptr<const monitor::Timeline> timeline_ =
      view::world_timeline(testing::attack_scene(300), model::FieldGeometry{}, testing::three_types());
  view::ViewState view_;
  view::DecisionStripOwner owner_;
};

TEST_F(DecisionStripOwner, NothingChangedMeansTheSameSeries) {
  ASSERT_TRUE(owner_.update(timeline_, view_, false));
  ASSERT_NE(owner_.series(), nullptr);
  ASSERT_TRUE(owner_.series()->wait_for(1, kWaitMs));
  owner_.update(timeline_, view_, false);  // the entry that came in
  EXPECT_FALSE(owner_.update(timeline_, view_, false));
  EXPECT_EQ(owner_.generation(), 1u);
  EXPECT_FALSE(owner_.filling(timeline_->size()));
}

TEST_F(DecisionStripOwner, EveryModelParameterRestartsTheSeries) {
  const std::vector<std::pair<const char*, std::function<void(model::ModelParams&)>>> changes = {
      {"shoot_threshold", [](model::ModelParams& p) { p.shoot_threshold = 0.3; }},
      {"d_unit", [](model::ModelParams& p) { p.d_unit = 2.5; }},
      {"press_radius", [](model::ModelParams& p) { p.press_radius = 4.0; }},
      {"xi_triangle_rule", [](model::ModelParams& p) { p.xi_triangle_rule = !p.xi_triangle_rule; }},
      {"xi_press_rule", [](model::ModelParams& p) { p.xi_press_rule = !p.xi_press_rule; }},
      {"trust_threshold", [](model::ModelParams& p) { p.trust_threshold = 1.0 / 900; }},
      {"kick_override", [](model::ModelParams& p) { p.kick_override = model::KickAbility{0.5, 1.0}; }},
  };
  owner_.update(timeline_, view_, false);
  std::size_t generation = owner_.generation();
  for (const auto& [name, change] : changes) {
    change(view_.params);
    EXPECT_TRUE(owner_.update(timeline_, view_, false)) << name;
    EXPECT_EQ(owner_.generation(), ++generation) << name << " did not restart the series";
    ASSERT_NE(owner_.series(), nullptr);
    EXPECT_TRUE(owner_.series()->config().params == view::model_params(view_)) << name;
  }
}

TEST_F(DecisionStripOwner, AnotherTimelineRestartsTheSeries) {
  owner_.update(timeline_, view_, false);
  const std::shared_ptr<const monitor::Timeline> other =
      view::world_timeline(testing::attack_scene(301), model::FieldGeometry{}, testing::three_types());
  EXPECT_TRUE(owner_.update(other, view_, false));
  EXPECT_EQ(owner_.generation(), 2u);
  ASSERT_TRUE(owner_.series()->wait_for(1, kWaitMs));
  EXPECT_EQ((*owner_.series())[0].cycle, 301);
}

// Left 9 on the goal line, unmarked (as in decision_series_test's strip): S over the paper's
// 0.6, so it shoots; with a threshold no S reaches the strip's entry must change with it.
TEST_F(DecisionStripOwner, TheStripsDecisionsFollowTheShootThreshold) {
  model::WorldState w = testing::attack_scene(300);
  w.player(model::Side::Left, 9).position = {52, 0};
  w.player(model::Side::Right, 1).position = {44, 12};
  w.ball.position = w.player(model::Side::Left, 9).position + model::Vec2{-0.3, 0};
  timeline_ = view::world_timeline(w, model::FieldGeometry{}, testing::three_types());
  owner_.update(timeline_, view_, false);
  ASSERT_TRUE(owner_.series()->wait_for(1, kWaitMs));
  ASSERT_EQ((*owner_.series())[0].action, model::OffensiveAction::Shoot);
  view_.params.shoot_threshold = 1.01;
  owner_.update(timeline_, view_, false);
  ASSERT_TRUE(owner_.series()->wait_for(1, kWaitMs));
  EXPECT_NE((*owner_.series())[0].action, model::OffensiveAction::Shoot);
}

TEST_F(DecisionStripOwner, ASeriesMadeWhileLoadingWaitsForResume) {
  owner_.update(timeline_, view_, /*loading=*/true);
  ASSERT_NE(owner_.series(), nullptr);
  EXPECT_TRUE(owner_.series()->held());
  EXPECT_TRUE(owner_.filling(timeline_->size()));
  owner_.resume();
  EXPECT_FALSE(owner_.series()->held());
  EXPECT_TRUE(owner_.series()->wait_for(1, kWaitMs));
}

}  // namespace
}  // namespace fieldlens
