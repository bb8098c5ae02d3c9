// The heatmap's fragment shader against the model's CPU functions, texel by texel.
#include <gtest/gtest.h>

#include <cmath>

#include "app/headless/egl_context.h"
#include "egl_test.h"
#include "app/render/heatmap_renderer.h"
#include "app/view/game_loading.h"
#include "app/view/xg_models.h"
#include "model/evaluation.h"
#include "model/interference.h"
#include "model/visual_angle.h"
#include "model/xg_field.h"
#include "scene.h"

namespace fieldlens::render {
namespace {

struct Comparison {
  double max_abs_diff = 0;
  long compared = 0;
  long ambiguous = 0;  // texels within 1e-4 m of an xi boundary (float vs double decides)
};

int cpu_xi(const model::Vec2& p, const model::GoalPosts& posts, const std::vector<model::Vec2>& opponents,
           const model::ModelParams& params) {
  return model::interference(p, posts, opponents, params).xi();
}

Comparison compare_with_cpu(const HeatmapInputs& in, const std::vector<float>& gpu, int w, int h) {
  model::ModelParams params;
  params.d_unit = in.d_unit;
  params.press_radius = in.press_radius;
  params.xi_triangle_rule = in.count_triangle;
  params.xi_press_rule = in.count_press;
  const model::GoalPosts posts{in.post1, in.post2};
  Comparison out;
  const double cx = in.pitch_length / w, cy = in.pitch_width / h;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const model::Vec2 p{-in.pitch_length / 2 + (i + 0.5) * cx, -in.pitch_width / 2 + (j + 0.5) * cy};
      const int xi = cpu_xi(p, posts, in.opponents, params);
      bool ambiguous = false;
      for (const model::Vec2& e : {model::Vec2(1e-4, 1e-4), model::Vec2(-1e-4, 1e-4), model::Vec2(1e-4, -1e-4),
                                  model::Vec2(-1e-4, -1e-4)})
        ambiguous = ambiguous || cpu_xi(p + e, posts, in.opponents, params) != xi;
      if (ambiguous) {
        ++out.ambiguous;
        continue;
      }
      const double s = model::shooting_success(model::goal_line_distance(p.x(), in.goal_x, in.d_unit),
                                               model::visual_angle(p, posts), in.f, in.f_max, xi);
      out.max_abs_diff = std::max(out.max_abs_diff, std::abs(s - gpu[static_cast<std::size_t>(j) * w + i]));
      ++out.compared;
    }
  return out;
}

class HeatmapGpu : public WithEgl<> {};

TEST_F(HeatmapGpu, MatchesTheCpuModelOnAHandBuiltAttack) {
  const model::WorldState world = testing::attack_scene();
  auto in = heatmap_inputs(world, model::FieldGeometry{}, testing::three_types(), std::nullopt, 1.0);
  ASSERT_TRUE(in);
  EXPECT_EQ(in->shooter, (model::PlayerRef{model::Side::Left, 9}));
  EXPECT_EQ(in->opponents.size(), 11u);
  EXPECT_DOUBLE_EQ(in->goal_x, 52.5);
  HeatmapRenderer heatmap;
  ASSERT_TRUE(heatmap.update(*in));
  ASSERT_EQ(heatmap.width(), 1050);
  ASSERT_EQ(heatmap.height(), 680);
  const Comparison c = compare_with_cpu(*in, heatmap.read_values(), heatmap.width(), heatmap.height());
  EXPECT_LE(c.max_abs_diff, 1e-4);
  EXPECT_LT(c.ambiguous, c.compared / 1000);
  // d_unit 10 spreads S out; still the same numbers.
  in->d_unit = 10.0;
  ASSERT_TRUE(heatmap.update(*in));
  EXPECT_LE(compare_with_cpu(*in, heatmap.read_values(), 1050, 680).max_abs_diff, 1e-4);
}

TEST_F(HeatmapGpu, MatchesTheCpuModelOnTheSampleGameRightAttacking) {
  const monitor::LoadResult sample = view::load_sample();
  ASSERT_FALSE(sample.timeline->empty()) << (sample.error ? sample.error->message : "");
  const auto index = sample.timeline->index_of(1137);
  ASSERT_TRUE(index);
  const model::WorldState world = sample.timeline->world(*index);
  const auto params = sample.timeline->params();
  // The right side attacks the goal at x = -52.5 (the goal_r at 1138).
  const auto in = heatmap_inputs(world, params.geometry, params.player_types,
                                 model::PlayerRef{model::Side::Right, 9}, 1.0);
  ASSERT_TRUE(in);
  EXPECT_DOUBLE_EQ(in->goal_x, -params.geometry.pitch_length / 2);
  EXPECT_LT(in->f, in->f_max + 1e-12);
  HeatmapRenderer heatmap;
  heatmap.update(*in);
  const Comparison c = compare_with_cpu(*in, heatmap.read_values(), heatmap.width(), heatmap.height());
  EXPECT_GT(c.compared, 700000);
  EXPECT_LE(c.max_abs_diff, 1e-4);
}

TEST_F(HeatmapGpu, TheCoarsePlayingGridHasTheSameValuesAtItsCentres) {
  auto in = heatmap_inputs(testing::attack_scene(), model::FieldGeometry{}, testing::three_types(), std::nullopt, 1.0);
  ASSERT_TRUE(in);
  in->cell = kHeatmapCellPlaying;
  HeatmapRenderer heatmap;
  heatmap.update(*in);
  const int w = static_cast<int>(std::lround(105.0 / kHeatmapCellPlaying));
  const int h = static_cast<int>(std::lround(68.0 / kHeatmapCellPlaying));
  ASSERT_EQ(heatmap.width(), w);
  ASSERT_EQ(heatmap.height(), h);
  EXPECT_LT(w, 1050 / 2);  // coarser than the paused grid
  EXPECT_LE(compare_with_cpu(*in, heatmap.read_values(), w, h).max_abs_diff, 1e-4);
}

TEST_F(HeatmapGpu, RendersOnlyWhenItsInputsChange) {
  const model::WorldState world = testing::attack_scene();
  auto in = heatmap_inputs(world, model::FieldGeometry{}, testing::three_types(), std::nullopt, 1.0);
  ASSERT_TRUE(in);
  HeatmapRenderer heatmap;
  EXPECT_TRUE(heatmap.update(*in));
  EXPECT_FALSE(heatmap.update(*in));
  EXPECT_EQ(heatmap.render_count(), 1);
  in->opponents[3].x() += 1.0;
  EXPECT_TRUE(heatmap.update(*in));
  EXPECT_EQ(heatmap.render_count(), 2);
}

// The "xG (fitted)" field, drawn by the same texture path: each texel is model::xg_at (the
// fitted model's probability of a shot from the texel's centre) for the bundled model. The
// texture is R32F, so a probability in [0, 1] keeps ~7 digits: 1e-6 is float rounding, and
// the double and float sums agree far inside the 1e-4 the issue asks for.
TEST_F(HeatmapGpu, TheXgFieldsTexelsAreTheFittedModelsProbability) {
  const monitor::LoadResult sample = view::load_sample();
  ASSERT_FALSE(sample.timeline->empty()) << (sample.error ? sample.error->message : "");
  const auto index = sample.timeline->index_of(1135);
  ASSERT_TRUE(index);
  const model::WorldState world = sample.timeline->world(*index);
  const auto params = sample.timeline->params();
  const model::XgModel* xg = view::bundled_xg_model();
  ASSERT_NE(xg, nullptr) << "this build has no assets/xg/default.json";
  const model::PlayerRef shooter{model::Side::Right, 9};
  const auto in = xg_heatmap_inputs(world, params.geometry, params.player_types, shooter, model::ModelParams{}, *xg);
  ASSERT_TRUE(in);
  ASSERT_TRUE(in->goalie) << "the left goalie is on the pitch at 1135";
  const model::FieldGeometry field = heatmap_field_geometry(*in);
  const model::XgShooter context = xg_shooter_of(*in);
  EXPECT_EQ(context.opponents.size(), 11u);
  for (const double cell : {kHeatmapCell, kHeatmapCellPlaying}) {
    SCOPED_TRACE(cell);
    auto at_cell = *in;
    at_cell.cell = cell;
    HeatmapRenderer heatmap;
    ASSERT_TRUE(heatmap.update(at_cell));
    const int w = heatmap.width(), h = heatmap.height();
    const std::vector<float> texels = heatmap.read_values();
    double max_diff = 0, lowest = 1, highest = 0;
    for (int j = 0; j < h; j += 7)
      for (int i = 0; i < w; i += 5) {
        const model::Vec2 p{-in->pitch_length / 2 + (i + 0.5) * in->pitch_length / w,
                            -in->pitch_width / 2 + (j + 0.5) * in->pitch_width / h};
        const double want = model::xg_at(*xg, p, field, context);
        const double got = texels[static_cast<std::size_t>(j) * w + i];
        max_diff = std::max(max_diff, std::abs(want - got));
        lowest = std::min(lowest, want);
        highest = std::max(highest, want);
      }
    EXPECT_LE(max_diff, 1e-6);
    EXPECT_LT(lowest, 0.01);   // far from the goal: next to nothing
    EXPECT_GT(highest, 0.3);   // at the mouth: a real chance
  }
  // The hover readout is the same model at the exact point.
  const model::Vec2 spot{-41.5, 3.0};
  EXPECT_NEAR(heatmap_readout(*in, spot).value, model::xg_at(*xg, spot, field, context), 1e-12);
}

TEST(HeatmapInputs, ShooterIsTheSelectionElseNearestTheBall) {
  const model::WorldState world = testing::attack_scene();
  const model::FieldGeometry field;
  const model::PlayerTypes types = testing::three_types();
  EXPECT_EQ(heatmap_shooter(world, field, types, std::nullopt), (model::PlayerRef{model::Side::Left, 9}));
  EXPECT_EQ(heatmap_shooter(world, field, types, model::PlayerRef{model::Side::Right, 4}),
            (model::PlayerRef{model::Side::Right, 4}));
  model::WorldState off = world;
  off.player(model::Side::Right, 4).state = 0;  // not on the pitch: fall back to the holder
  EXPECT_EQ(heatmap_shooter(off, field, types, model::PlayerRef{model::Side::Right, 4}),
            (model::PlayerRef{model::Side::Left, 9}));
  // A dead ball hands it to the side that restarts: corner_kick_r -> right's nearest.
  model::WorldState corner = world;
  corner.play_mode = model::PlayMode::CornerKick_Right;
  EXPECT_EQ(heatmap_shooter(corner, field, types, std::nullopt)->side, model::Side::Right);
  const auto in = heatmap_inputs(world, model::FieldGeometry{}, testing::three_types(),
                                 model::PlayerRef{model::Side::Right, 4}, 1.0);
  ASSERT_TRUE(in);
  EXPECT_DOUBLE_EQ(in->goal_x, -52.5);
  EXPECT_DOUBLE_EQ(in->f, 0.025);  // r4 is type 1
  EXPECT_DOUBLE_EQ(in->f_max, 0.027);
}

}  // namespace
}  // namespace fieldlens::render
