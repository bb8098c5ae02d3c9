// What-if in the GUI, headless with injected ImGui 1.86 input: a left-drag moves an object in
// the view's what-if layer (never the timeline), the decisions and heatmap inputs of the same
// frame are the model's on the edited world, wheel-while-dragging turns the body, Esc /
// Shift+Esc reset, Ctrl+Z / Ctrl+Y step through the gestures. Plus the inspector's numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "imgui.h"

#include "app/headless/headless_renderer.h"
#include "app/render/field_layers.h"
#include "app/scene/embedded_formations.h"
#include "app/ui/panels.h"
#include "app/view/keys.h"
#include "app/view/what_if_analysis.h"
#include "model/decision_text.h"
#include "model/evaluation.h"
#include "model/world_decisions.h"
#include "scene.h"

namespace fieldlens {
namespace {

using model::PlayerRef;
using model::Side;

constexpr PlayerRef kL9{Side::Left, 9};
constexpr PlayerRef kR5{Side::Right, 5};
// L9 is grabbed this far from its centre, away from the ball 0.63 m beside it.
const model::Vec2 kGrabL9{-0.4, -0.3};

class WhatIfUi : public ::testing::Test {
 protected:
  void SetUp() override {
    std::vector<model::WorldState> worlds;
    for (int i = 0; i < 5; ++i) worlds.push_back(testing::attack_scene(100 + i));
    source_ = std::make_unique<view::WorldListSource>(worlds, model::FieldGeometry{}, testing::three_types());
    std::string error;
    renderer_ = headless::HeadlessRenderer::create(1280, 800, error);
    if (!renderer_) GTEST_SKIP() << "no headless EGL here: " << error;
    view_.current = 2;
    view_.overlays.set(view::Overlay::Heatmap, true);
    view_.overlays.set(view::Overlay::Decisions, true);
    idle(2);
  }
  void idle(int frames = 1) {
    for (int i = 0; i < frames; ++i) renderer_->frame(view_, *source_, status_);
  }
  ImGuiIO& io() { return renderer_->io(); }
  void mouse_to(const model::Vec2& screen) {
    io().MousePos = ImVec2(static_cast<float>(screen.x()), static_cast<float>(screen.y()));
    idle();
  }
  view::FieldTransform transform() const {
    return view::FieldTransform(renderer_->renderer().field_viewport(), source_->geometry(), view_.camera);
  }
  model::Vec2 screen_of(const model::Vec2& field_point) const { return transform().to_screen(field_point); }
  // Press at field point `from`, move there in `steps`, release at `to`.
  void drag(const model::Vec2& from, const model::Vec2& to, int steps = 4, float wheel_mid_drag = 0) {
    mouse_to(screen_of(from));
    io().MouseDown[0] = true;
    idle();
    for (int i = 1; i <= steps; ++i) {
      if (i == steps / 2 && wheel_mid_drag != 0) io().MouseWheel = wheel_mid_drag;
      mouse_to(screen_of(from + (to - from) * (static_cast<double>(i) / steps)));
    }
    io().MouseDown[0] = false;
    idle();
  }
  void press(int key, bool ctrl = false, bool shift = false) {
    io().KeyCtrl = ctrl;
    io().KeyShift = shift;
    io().KeysDown[key] = true;
    idle();
    io().KeysDown[key] = false;
    idle();
    io().KeyCtrl = io().KeyShift = false;
  }
  const model::WorldState& recorded() const { return recorded_; }
  const model::WorldState& shown() const { return renderer_->renderer().world(); }
  std::optional<render::HeatmapInputs> expected_inputs(const model::WorldState& world) const {
    auto inputs = render::heatmap_inputs(world, source_->geometry(), source_->player_types(), view_.selected,
                                         view_.params.d_unit);
    if (inputs) inputs->cell = render::kHeatmapCell;
    return inputs;
  }
  model::WorldDecisions decisions(const model::WorldState& world) const {
    const auto& formation = render::default_formation();
    return model::decide_all(world, source_->geometry(), source_->player_types(), {*formation, *formation}, {});
  }

  std::unique_ptr<view::WorldListSource> source_;
  std::unique_ptr<headless::HeadlessRenderer> renderer_;
  view::ViewState view_;
  view::FrameStatus status_;
  const model::WorldState recorded_ = testing::attack_scene(102);
};

TEST_F(WhatIfUi, DraggingADefenderMovesItInTheLayerAndTheModelFollowsOnTheEditedWorld) {
  ASSERT_TRUE(render::default_formation()) << "no embedded formation";
  press(view::keys::kDigit0 + 9);  // select L9: the heatmap's shooter
  ASSERT_EQ(view_.selected, kL9);
  const auto inputs_before = renderer_->renderer().last_heatmap_inputs();
  ASSERT_TRUE(inputs_before);
  EXPECT_EQ(*inputs_before, *expected_inputs(recorded()));
  const model::WorldDecisions before = decisions(recorded());
  const model::PlayerDecision* l9_before = before.find(kL9);
  ASSERT_TRUE(l9_before && l9_before->offense);

  // R5 from its place into L9's shot triangle (L9 at (38, 4), the posts at x = 52.5, y = +-7).
  const model::Vec2 a = recorded().player(kR5.side, kR5.unum).position;
  const model::Vec2 b{45, 3.5};
  drag(a, b);

  // The layer holds the move; the drag kept the selection; the timeline is untouched.
  EXPECT_EQ(view_.selected, kL9);
  const model::WhatIfLayer& layer = view_.what_if.layer();
  ASSERT_EQ(layer.players.size(), 1u);
  EXPECT_EQ(layer.players[0].player, kR5);
  ASSERT_TRUE(layer.players[0].position);
  EXPECT_NEAR(layer.players[0].position->x(), b.x(), 0.1);
  EXPECT_NEAR(layer.players[0].position->y(), b.y(), 0.1);
  EXPECT_EQ(source_->world(2), recorded());
  EXPECT_EQ(renderer_->renderer().recorded_world(), recorded());
  EXPECT_EQ(view_.what_if.history().undo_depth(), 1u);  // the whole drag is one step

  // The shown world is layer.apply(recorded); heatmap and decisions are the model's on it.
  const model::WorldState edited = layer.apply(recorded());
  EXPECT_EQ(shown(), edited);
  const auto inputs_after = renderer_->renderer().last_heatmap_inputs();
  ASSERT_TRUE(inputs_after);
  EXPECT_EQ(*inputs_after, *expected_inputs(edited));
  EXPECT_NE(*inputs_after, *inputs_before);
  const model::WorldDecisions after = decisions(edited);
  const model::PlayerDecision* l9_after = after.find(kL9);
  ASSERT_TRUE(l9_after && l9_after->offense);
  // R5 now stands in L9's triangle: one more interfering opponent, so a lower S (Model 1).
  EXPECT_EQ(l9_after->offense->own.interference.in_triangle, l9_before->offense->own.interference.in_triangle + 1);
  EXPECT_LT(l9_after->offense->own.s, l9_before->offense->own.s);
  const auto analysis = view::analyse_player(shown(), source_->geometry(), source_->player_types(), kL9,
                                             view_.params.d_unit, render::formations_for(view_));
  ASSERT_TRUE(analysis);
  EXPECT_EQ(analysis->reason, model::explain(*l9_after));
  EXPECT_DOUBLE_EQ(analysis->shot.s, l9_after->offense->own.s);

  // Undo restores the recorded world and its inputs; redo brings the move back.
  press(view::keys::letter('Z'), true);
  EXPECT_TRUE(view_.what_if.empty());
  EXPECT_EQ(shown(), recorded());
  EXPECT_EQ(*renderer_->renderer().last_heatmap_inputs(), *inputs_before);
  press(view::keys::letter('Y'), true);
  EXPECT_EQ(shown(), edited);
  EXPECT_EQ(*renderer_->renderer().last_heatmap_inputs(), *inputs_after);
}

// The drag follows the docked layout: with a wide side panel the field is narrower, and the
// dragged player lands on the field point under the cursor in that field.
TEST_F(WhatIfUi, ADragLandsWhereTheNarrowedFieldSays) {
  view_.side_panel_width = 500;
  idle(2);
  ASSERT_NEAR(renderer_->renderer().field_viewport().size.x(), 780, 0.5);
  const model::Vec2 a = recorded().player(kR5.side, kR5.unum).position;
  const model::Vec2 b{20, -12};
  drag(a, b);
  const model::WhatIfLayer& layer = view_.what_if.layer();
  ASSERT_EQ(layer.players.size(), 1u);
  EXPECT_EQ(layer.players[0].player, kR5);
  ASSERT_TRUE(layer.players[0].position);
  EXPECT_NEAR(layer.players[0].position->x(), b.x(), 0.1);
  EXPECT_NEAR(layer.players[0].position->y(), b.y(), 0.1);
}

TEST_F(WhatIfUi, TheEditFollowsTheCurrentShowAndTheWheelTurnsADraggedPlayer) {
  const model::Vec2 a = recorded().player(kL9.side, kL9.unum).position;
  drag(a + kGrabL9, model::Vec2{30, -10} + kGrabL9, 4, 2.0f);  // two wheel notches mid-drag
  EXPECT_FALSE(view_.selected);  // a drag is not a click
  const model::Player& l9 = shown().player(kL9.side, kL9.unum);
  EXPECT_NEAR(l9.position.x(), 30, 0.1);
  EXPECT_NEAR(l9.position.y(), -10, 0.1);
  EXPECT_NEAR(l9.body_deg, recorded().player(kL9.side, kL9.unum).body_deg + 30.0, 1e-9);
  EXPECT_EQ(view_.camera.zoom, 1.0);  // the wheel did not zoom
  // Stepping to another show keeps the overlay over it.
  press(view::keys::kRight);
  EXPECT_EQ(view_.current, 3u);
  EXPECT_EQ(renderer_->renderer().recorded_world(), source_->world(3));
  EXPECT_NEAR(shown().player(kL9.side, kL9.unum).position.x(), 30, 0.1);
}

TEST_F(WhatIfUi, EscapeResetsAllShiftEscapeTheSelectedPlayerOnly) {
  const model::Vec2 l9 = recorded().player(kL9.side, kL9.unum).position;
  const model::Vec2 r5 = recorded().player(kR5.side, kR5.unum).position;
  drag(l9 + kGrabL9, l9 + kGrabL9 + model::Vec2{-5, 3});
  drag(r5, r5 + model::Vec2{-4, -2});
  drag(recorded().ball.position, {0, 0});
  EXPECT_EQ(view_.what_if.layer().edited_objects().size(), 3u);
  EXPECT_NEAR(shown().ball.position.norm(), 0, 0.1);
  // Click R5 (where it is now) to select it, then Shift+Esc: only R5 goes back.
  mouse_to(screen_of(shown().player(kR5.side, kR5.unum).position));
  io().MouseDown[0] = true;
  idle();
  io().MouseDown[0] = false;
  idle();
  ASSERT_EQ(view_.selected, kR5);
  press(view::keys::kEscape, false, true);
  EXPECT_EQ(shown().player(kR5.side, kR5.unum).position, r5);
  EXPECT_NE(shown().player(kL9.side, kL9.unum).position, l9);
  press(view::keys::kEscape);
  EXPECT_TRUE(view_.what_if.empty());
  EXPECT_EQ(shown(), recorded());
  // Each reset is one undo step.
  press(view::keys::letter('Z'), true);
  EXPECT_EQ(view_.what_if.layer().edited_objects().size(), 2u);
}

TEST_F(WhatIfUi, DeleteTakesTheSelectedPlayerOffThePitchInTheLayerOnly) {
  press(view::keys::kDigit0 + 5);  // select L5
  ASSERT_EQ(view_.selected, (PlayerRef{Side::Left, 5}));
  press(view::keys::kDelete);
  EXPECT_FALSE(view_.selected);
  EXPECT_FALSE(shown().player(Side::Left, 5).on_pitch());
  EXPECT_TRUE(source_->world(2).player(Side::Left, 5).on_pitch());  // the recording keeps it
  EXPECT_FALSE(decisions(shown()).find({Side::Left, 5}));          // and the model no longer sees it
  press(view::keys::letter('Z'), true);
  EXPECT_TRUE(shown().player(Side::Left, 5).on_pitch());
  press(view::keys::kDelete);  // nobody selected: nothing happens
  EXPECT_TRUE(view_.what_if.empty());
}

TEST_F(WhatIfUi, TheFieldMenuAddsAPlayerAtTheRightClickAndRemovesTheOneUnderIt) {
  press(view::keys::kDigit0 + 5);
  press(view::keys::kDelete);  // a free slot on the left: unum 5
  const model::Vec2 spot{-10, 20};
  const model::Vec2 at = screen_of(spot);
  mouse_to(at);
  io().MouseDown[1] = true;
  idle();
  io().MouseDown[1] = false;
  idle(2);
  // The popup opens at the cursor; its first item is "Add left 5 here".
  mouse_to(at + model::Vec2{40, 16});
  io().MouseDown[0] = true;
  idle();
  io().MouseDown[0] = false;
  idle(2);
  const model::Player& l5 = shown().player(Side::Left, 5);
  ASSERT_TRUE(l5.on_pitch());
  EXPECT_NEAR(l5.position.x(), spot.x(), 0.5);
  EXPECT_NEAR(l5.position.y(), spot.y(), 0.5);
  EXPECT_EQ(view_.selected, (PlayerRef{Side::Left, 5}));
  ASSERT_TRUE(decisions(shown()).find({Side::Left, 5}));  // the model sees the new player
  EXPECT_EQ(view_.what_if.history().undo_depth(), 2u);     // remove, add: one step each
  press(view::keys::letter('Z'), true);
  EXPECT_FALSE(shown().player(Side::Left, 5).on_pitch());

  // Right click on R5: the menu's third item removes it.
  const model::Vec2 r5 = screen_of(shown().player(Side::Right, 5).position);
  mouse_to(r5);
  io().MouseDown[1] = true;
  idle();
  io().MouseDown[1] = false;
  idle(2);
  const float line = ImGui::GetTextLineHeightWithSpacing();
  mouse_to(r5 + model::Vec2{40, 16 + 2 * line});
  io().MouseDown[0] = true;
  idle();
  io().MouseDown[0] = false;
  idle(2);
  EXPECT_FALSE(shown().player(Side::Right, 5).on_pitch());
  EXPECT_TRUE(source_->world(2).player(Side::Right, 5).on_pitch());
}

TEST_F(WhatIfUi, OverlaysAndTheInspectorUseTheScenesFormations) {
  const model::Formation f442 = scene::embedded_formation("4-4-2").value();
  const model::Formation f433 = scene::embedded_formation("4-3-3").value();
  EXPECT_EQ(render::formations_for(view_)->at(1).name, render::default_formation()->name);
  view_.formations = std::array<model::Formation, 2>{f442, f433};
  EXPECT_EQ(render::formations_for(view_)->at(1).name, "4-3-3");
  // The ball in the left side's own half: right players go home, and some home differs
  // between 4-3-3 and 4-4-2.
  model::WorldState w = recorded();
  w.player(Side::Left, 9).position = {-30, 0};
  w.ball.position = {-29.4, 0};
  const auto with_433 = model::decide_all(w, {}, source_->player_types(), {f442, f433}, {});
  const auto with_442 = model::decide_all(w, {}, source_->player_types(), {f442, f442}, {});
  std::optional<PlayerRef> differs;
  for (int unum = 2; unum <= 11 && !differs; ++unum) {
    const auto* a = with_433.find({Side::Right, unum});
    const auto* b = with_442.find({Side::Right, unum});
    if (a && b && a->defense && b->defense && a->defense->target != b->defense->target) differs = PlayerRef{Side::Right, unum};
  }
  ASSERT_TRUE(differs) << "no right player's decision depends on the formation here";
  const auto a = view::analyse_player(w, {}, source_->player_types(), *differs, 1.0, render::formations_for(view_));
  ASSERT_TRUE(a && a->decision && a->decision->defense);
  EXPECT_EQ(a->decision->defense->target, with_433.find(*differs)->defense->target);
}

TEST(WhatIfAnalysis, TheInspectorNumbersAreTheModelFunctions) {
  const model::WorldState world = testing::attack_scene();
  const model::FieldGeometry field;
  const auto types = testing::three_types();
  const auto a = view::analyse_player(world, field, types, kR5, 1.0, render::formations_for(view::ViewState{}));
  ASSERT_TRUE(a);
  const model::ShotEvaluation& s = a->shot;
  EXPECT_DOUBLE_EQ(s.s, model::shooting_success(s.d, s.alpha, s.kick.f, s.kick.f_max, s.interference.xi()));
  EXPECT_DOUBLE_EQ(s.d, 52.5 + world.player(kR5.side, kR5.unum).position.x());  // R attacks x = -52.5
  EXPECT_DOUBLE_EQ(a->defensive, model::defensive(a->own_d, a->own_alpha));
  EXPECT_EQ(a->paper_gradient, model::paper_gradient(a->own_d, a->own_alpha));
  ASSERT_TRUE(a->holder);
  EXPECT_EQ(*a->holder, kL9);
  EXPECT_FALSE(a->believe);  // the holder is an opponent: no message to weigh
  const auto l5 = view::analyse_player(world, field, types, {Side::Left, 5}, 1.0, render::formations_for(view::ViewState{}));
  ASSERT_TRUE(l5 && l5->believe);
  const double dist = (world.player(kL9.side, kL9.unum).position - world.player(Side::Left, 5).position).norm();
  EXPECT_DOUBLE_EQ(*l5->believe, model::believe(dist));
  EXPECT_EQ(l5->trusted, model::trusted(*l5->believe, model::ModelParams{}.trust_threshold));
  EXPECT_FALSE(a->reason.empty());
  EXPECT_FALSE(view::analyse_player(world, field, types, {Side::Left, 12}, 1.0, nullptr));
}

}  // namespace
}  // namespace fieldlens
