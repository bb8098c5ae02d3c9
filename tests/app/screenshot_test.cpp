// Golden-image tests of the whole frame, headless. Regenerate the goldens (then LOOK at
// them and at the diff in review) with:
//   FIELDLENS_UPDATE_GOLDENS=1 ctest --test-dir build -R Screenshot
// On a mismatch the actual picture and a diff (differing pixels red) are written into the
// build folder and named in the failure message.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "app/gui/settings.h"
#include "app/headless/headless_renderer.h"
#include "app/view/decision_strip_owner.h"
#include "app/view/game_loading.h"
#include "app/view/timeline_source.h"
#include "golden_check.h"

namespace fieldlens {
namespace {

constexpr int kWidth = 640, kHeight = 400;

struct Shot {
  const char* name;
  int cycle;
  bool ui;
  bool heatmap;
  std::optional<model::PlayerRef> selected;
  bool arcs = false;
  bool model_overlays = false;  // gradient, decisions, zones, trust
};

void render_shots(const std::shared_ptr<monitor::Timeline>& timeline, const std::vector<Shot>& shots) {
  std::string error;
  auto renderer = headless::HeadlessRenderer::create(kWidth, kHeight, error);
  if (!renderer) GTEST_SKIP() << "no headless EGL here: " << error;
  const view::TimelineSource source(timeline);
  view::FrameStatus status;
  status.source_label = "golden";
  for (const Shot& shot : shots) {
    SCOPED_TRACE(shot.name);
    const auto index = timeline->index_of(shot.cycle);
    ASSERT_TRUE(index) << "cycle " << shot.cycle;
    view::ViewState view;
    view.current = *index;
    view.show_ui = shot.ui;
    view.selected = shot.selected;
    view.show_stamina = shot.ui;
    view.overlays.set(view::Overlay::Heatmap, shot.heatmap);
    view.overlays.set(view::Overlay::Arcs, shot.arcs);
    for (const auto o : {view::Overlay::Gradient, view::Overlay::Decisions, view::Overlay::Zones, view::Overlay::Trust})
      view.overlays.set(o, shot.model_overlays);
    check_golden(shot.name, renderer->render(view, source, status, 3));
  }
}

TEST(Screenshot, SampleGame) {
  const monitor::LoadResult sample = view::load_sample();
  ASSERT_FALSE(sample.timeline->empty()) << (sample.error ? sample.error->message : "");
  render_shots(sample.timeline, {
                                    {"sample_1130_field", 1130, false, false, std::nullopt},
                                    {"sample_1137_ui", 1137, true, false, model::PlayerRef{model::Side::Right, 9}},
                                    {"sample_1137_heatmap", 1137, false, true, model::PlayerRef{model::Side::Right, 9}},
                                    {"sample_1100_arcs", 1100, false, false, std::nullopt, true},
                                    {"sample_1100_model", 1100, false, false, model::PlayerRef{model::Side::Left, 6}, false, true},
                                });
}

// What a first run of `fieldlens` shows, at the window's default size: the settings' defaults
// (heatmap, arcs, decisions; the ball holder auto-selected), the side panel with the inspector
// beside the pitch, the decision strip filled under the timeline.
TEST(Screenshot, TheDefaultWindowFrame) {
  const monitor::LoadResult sample = view::load_sample();
  ASSERT_FALSE(sample.timeline->empty()) << (sample.error ? sample.error->message : "");
  const gui::Settings defaults;
  std::string error;
  auto renderer = headless::HeadlessRenderer::create(defaults.window_width, defaults.window_height, error);
  if (!renderer) GTEST_SKIP() << "no headless EGL here: " << error;
  view::ViewState view;
  gui::apply_settings(defaults, view);
  ASSERT_TRUE(view.overlays[view::Overlay::Heatmap]);
  ASSERT_TRUE(view.show_side_panel);
  view::DecisionStripOwner decisions;
  decisions.update(sample.timeline, view, /*loading=*/false);
  ASSERT_NE(decisions.series(), nullptr) << "no embedded formation";
  const view::TimelineSource source(sample.timeline);
  ASSERT_TRUE(decisions.series()->wait_for(source.size(), 20000));
  view::FrameStatus status;
  status.source_label = "golden";
  status.decisions = decisions.series();
  const headless::Image frame = renderer->render(view, source, status, 3);
  ASSERT_TRUE(view.selected) << "auto-select picked no ball holder";
  ASSERT_TRUE(renderer->renderer().last_heatmap_inputs()) << "no heatmap drawn";
  EXPECT_GT(renderer->renderer().side_panel_rect()[2], 0);
  check_golden("sample_default_window", frame);
}

// The bundled sample headless at the goldens' size, with the status line they show.
class SampleGoldens : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(sample.timeline->empty()) << (sample.error ? sample.error->message : "");
    std::string error;
    renderer = headless::HeadlessRenderer::create(kWidth, kHeight, error);
    if (!renderer) GTEST_SKIP() << "no headless EGL here: " << error;
    status.source_label = "golden";
  }
  const monitor::LoadResult sample = view::load_sample();
  const view::TimelineSource source{sample.timeline};
  view::FrameStatus status;
  std::unique_ptr<headless::HeadlessRenderer> renderer;
};

// Each analysis overlay alone, the Defensive and the fitted xG fields, and all of them together, on the
// sample's attack before the goal at 1138 (the right side's 9 shoots), with its model numbers.
TEST_F(SampleGoldens, EachOverlayAloneAndAllTogether) {
  const auto index = sample.timeline->index_of(1135);
  ASSERT_TRUE(index);
  const auto shot = [&](const std::string& name, const std::vector<view::Overlay>& overlays,
                        view::HeatmapField field = view::HeatmapField::ShootingSuccess) {
    SCOPED_TRACE(name);
    view::ViewState view;
    view.current = *index;
    view.show_ui = false;
    view.selected = model::PlayerRef{model::Side::Right, 9};
    view.overlay_options.heatmap_field = field;
    for (const view::Overlay o : overlays) view.overlays.set(o, true);
    check_golden(name, renderer->render(view, source, status, 3));
  };
  using O = view::Overlay;
  shot("overlay_1135_heatmap", {O::Heatmap});
  shot("overlay_1135_defensive", {O::Heatmap, O::Arcs}, view::HeatmapField::Defensive);
  shot("overlay_1135_xg", {O::Heatmap}, view::HeatmapField::Xg);
  shot("overlay_1135_arcs", {O::Arcs});
  shot("overlay_1135_gradient", {O::Gradient});
  shot("overlay_1135_decisions", {O::Decisions});
  shot("overlay_1135_zones", {O::Zones});
  shot("overlay_1135_trust", {O::Trust});
  shot("overlay_1135_all", {O::Heatmap, O::Arcs, O::Gradient, O::Decisions, O::Zones, O::Trust});
  shot("overlay_1135_dominance", {O::Dominance});
  shot("overlay_1135_pitch_control", {O::PitchControl, O::Heatmap});  // pitch control takes the heatmap's place
}

// The everyday tools on the sample's attack: the trails of the ball and the right side's 9
// over the last 50 cycles; the measuring line with its readout, and the loop on the timeline.
TEST_F(SampleGoldens, TrailsMeasureAndLoop) {
  const auto index = sample.timeline->index_of(1137);
  ASSERT_TRUE(index);
  view::ViewState view;
  view.current = *index;
  view.show_ui = false;
  view.selected = model::PlayerRef{model::Side::Right, 9};
  view.overlays.set(view::Overlay::Trails, true);  // the default length (50), as `render` draws it
  check_golden("tools_1137_trails", renderer->render(view, source, status, 3));
  view.overlays.set(view::Overlay::Trails, false);
  view.show_ui = true;
  view.show_side_panel = false;  // the pitch at the frame's width, the readout beside the line
  view.measure = view::MeasureLine{{-20, 10}, {5, -8}};
  view.loop = view::LoopRange{*index - 60, *index + 20};
  check_golden("tools_1137_measure_loop", renderer->render(view, source, status, 3));
}

TEST(Screenshot, FixtureGame4) {
  const std::filesystem::path log = std::filesystem::path(FIELDLENS_FIXTURES_DIR) / "game4_short_v6.rcg.gz";
  if (!std::filesystem::exists(log)) GTEST_SKIP() << "fixture absent: " << log;
  const monitor::LoadResult loaded = monitor::load_rcg_file(log.string());
  ASSERT_FALSE(loaded.timeline->empty()) << (loaded.error ? loaded.error->message : "");
  render_shots(loaded.timeline, {
                                    {"game4_0050_field", 50, false, false, std::nullopt},
                                    {"game4_0150_ui", 150, true, false, model::PlayerRef{model::Side::Left, 10}},
                                });
}

}  // namespace
}  // namespace fieldlens
