// The model-parameter panel drives the overlays: a click in the real panel (headless, injected
// mouse input) changes the heatmap's inputs, its texture and its contours in the same frame;
// the hover readout is the model at the point.
#include <gtest/gtest.h>

#include "imgui.h"
#include "imgui_internal.h"

#include "app/headless/headless_renderer.h"
#include "app/render/heatmap_contours.h"
#include "app/render/heatmap_renderer.h"
#include "model/evaluation.h"
#include "scene.h"

namespace fieldlens {
namespace {

class OverlayPanel : public ::testing::Test {
 protected:
  void SetUp() override {
    source_ = std::make_unique<view::WorldListSource>(std::vector<model::WorldState>{testing::attack_scene()},
                                                      model::FieldGeometry{}, testing::three_types());
    std::string error;
    renderer_ = headless::HeadlessRenderer::create(1280, 800, error);
    if (!renderer_) GTEST_SKIP() << "no headless EGL here: " << error;
    view_.overlays.set(view::Overlay::Heatmap, true);
    view_.overlays.set(view::Overlay::Decisions, true);
    view_.show_inspector = false;
    view_.show_model_panel = true;
    idle(3);
  }
  void idle(int frames = 1) {
    for (int i = 0; i < frames; ++i) renderer_->frame(view_, *source_, status_);
  }
  void click(ImVec2 at) {
    renderer_->io().MousePos = at;
    idle();
    renderer_->io().MouseDown[0] = true;
    idle();
    renderer_->io().MouseDown[0] = false;
    idle();
  }
  // The centre of the section's first widget (the xi triangle-rule checkbox's box): in the
  // side panel, under the "Model parameters" header (the inspector's section is hidden).
  ImVec2 first_checkbox() {
    renderer_->io();  // makes the renderer's ImGui context current
    const ImGuiWindow* panel = ImGui::FindWindowByName("##side_panel");
    EXPECT_NE(panel, nullptr);
    if (!panel) return {};
    const ImGuiStyle& style = ImGui::GetStyle();
    const float box = ImGui::GetFrameHeight();
    return ImVec2(panel->Pos.x + style.WindowPadding.x + box / 2,
                  panel->Pos.y + style.WindowPadding.y + box + style.ItemSpacing.y + box / 2);
  }

  std::unique_ptr<view::WorldListSource> source_;
  std::unique_ptr<headless::HeadlessRenderer> renderer_;
  view::ViewState view_;
  view::FrameStatus status_;
};

TEST_F(OverlayPanel, UntickingTheTriangleRuleRedrawsTheHeatmapWithoutIt) {
  const frame::Frame& frame = renderer_->renderer();
  ASSERT_TRUE(frame.last_heatmap_inputs());
  ASSERT_TRUE(frame.last_heatmap_inputs()->count_triangle);
  const int renders = frame.heatmap()->render_count();
  const std::vector<float> before = frame.heatmap()->read_values();
  click(first_checkbox());
  EXPECT_FALSE(view_.params.xi_triangle_rule);
  // The frame of the click already shows it (the panel runs before the field's overlays).
  ASSERT_TRUE(frame.last_heatmap_inputs());
  EXPECT_FALSE(frame.last_heatmap_inputs()->count_triangle);
  EXPECT_GT(frame.heatmap()->render_count(), renders);
  const std::vector<float> after = frame.heatmap()->read_values();
  ASSERT_EQ(after.size(), before.size());
  long higher = 0;
  for (std::size_t i = 0; i < after.size(); ++i) higher += after[i] > before[i] + 1e-6f;
  EXPECT_GT(higher, 1000);  // fewer opponents counted: S rises behind every defender's shadow
}

TEST_F(OverlayPanel, TheShootThresholdIsAlwaysAContour) {
  view_.params.shoot_threshold = 0.3;
  idle();
  const render::HeatmapContours* contours = renderer_->renderer().contours();
  ASSERT_NE(contours, nullptr);
  int thresholds = 0;
  for (const render::ContourLine& line : contours->lines())
    if (line.shoot_threshold) {
      ++thresholds;
      EXPECT_DOUBLE_EQ(line.level, 0.3);
      EXPECT_FALSE(line.segments.empty());
    }
  EXPECT_EQ(thresholds, 1);
}

TEST_F(OverlayPanel, TheDefensiveFieldIsDForTheSideWithoutTheBall) {
  view_.overlay_options.heatmap_field = view::HeatmapField::Defensive;
  idle();
  const auto& in = renderer_->renderer().last_heatmap_inputs();
  ASSERT_TRUE(in);
  EXPECT_TRUE(in->defensive);
  EXPECT_EQ(in->shooter.side, model::Side::Right);
  EXPECT_DOUBLE_EQ(in->goal_x, 52.5);  // the right side's own goal
  const std::vector<float> values = renderer_->renderer().heatmap()->read_values();
  const int w = renderer_->renderer().heatmap()->width();
  const int h = renderer_->renderer().heatmap()->height();
  // Texel centres against the model's D (float shader vs double).
  for (const auto& [i, j] : {std::pair{1000, 340}, std::pair{900, 300}, std::pair{525, 100}, std::pair{1049, 339}}) {
    const model::Vec2 p{-52.5 + (i + 0.5) * 105.0 / w, -34 + (j + 0.5) * 68.0 / h};
    const render::HeatmapReadout r = render::heatmap_readout(*in, p);
    EXPECT_NEAR(values[static_cast<std::size_t>(j) * w + i], r.value, 1e-4) << i << "," << j;
    EXPECT_NEAR(r.value, model::defensive(r.d, r.alpha), 1e-15);
  }
}

TEST(HeatmapReadout, IsTheModelAtThePoint) {
  const auto in = render::heatmap_inputs(testing::attack_scene(), model::FieldGeometry{}, testing::three_types(),
                                         std::nullopt, 1.0);
  ASSERT_TRUE(in);
  // Right in front of the goal, right 2 (42, 20) is far; (45, 0): d = 7.5.
  const render::HeatmapReadout r = render::heatmap_readout(*in, {45.0, 0.0});
  EXPECT_DOUBLE_EQ(r.d, 7.5);
  EXPECT_NEAR(r.alpha, 2 * std::atan(7.01 / 7.5), 1e-12);
  EXPECT_DOUBLE_EQ(r.value, model::shooting_success(r.d, r.alpha, in->f, in->f_max, r.xi()));
  // Next to an opponent: it presses.
  const model::Vec2 o = in->opponents[4];
  const render::HeatmapReadout near = render::heatmap_readout(*in, o + model::Vec2(0.5, 0.0));
  EXPECT_GE(near.xi(), 1);
}

// While playing the contours are re-marched every show on a coarser grid (llvmpipe pays per
// segment); they still follow the model's S at their level, and paused they refine.
TEST(HeatmapContours, PlayingMarchesACoarserGridThatStillFollowsTheLevel) {
  auto in = render::heatmap_inputs(testing::attack_scene(), model::FieldGeometry{}, testing::three_types(),
                                   std::nullopt, 1.0);
  ASSERT_TRUE(in);
  in->cell = render::kHeatmapCell;
  EXPECT_DOUBLE_EQ(render::contour_cell(*in), render::kContourCellMin);
  render::HeatmapContours paused;
  ASSERT_TRUE(paused.update(*in, {0.01, 0.1}, 0.6));
  in->cell = render::kHeatmapCellPlaying;
  EXPECT_DOUBLE_EQ(render::contour_cell(*in), render::kContourCellPlaying);
  render::HeatmapContours playing;
  ASSERT_TRUE(playing.update(*in, {0.01, 0.1}, 0.6));
  ASSERT_EQ(playing.lines().size(), paused.lines().size());
  for (std::size_t k = 0; k < playing.lines().size(); ++k) {
    const render::ContourLine& line = playing.lines()[k];
    ASSERT_FALSE(line.segments.empty()) << line.level;
    EXPECT_LT(line.segments.size() * 2, paused.lines()[k].segments.size()) << line.level;
    // Within a coarse cell of each end, S crosses the level: the line is where it belongs.
    for (const model::ContourSegment& s : line.segments) {
      double lo = 1e9, hi = -1e9;
      for (const double dx : {-0.8, 0.0, 0.8})
        for (const double dy : {-0.8, 0.0, 0.8}) {
          const double v = render::heatmap_readout(*in, s.a + model::Vec2(dx, dy)).value;
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
      EXPECT_LE(lo, line.level) << s.a.transpose();
      EXPECT_GE(hi, line.level) << s.a.transpose();
    }
  }
}

}  // namespace
}  // namespace fieldlens
