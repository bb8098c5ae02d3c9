// Both sources of the dominance and pitch-control fields (the fragment shader and the CPU's float
// grid) against the model's double-precision reference (model/pitch_control.h), texel by texel,
// on the bundled sample game (a real recording), and against each other, colours included; and
// the overlays following a what-if drag in the frame it happens.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/headless/egl_context.h"
#include "egl_test.h"
#include "app/headless/headless_renderer.h"
#include "app/render/pitch_control_renderer.h"
#include "app/view/game_loading.h"
#include "app/view/timeline_source.h"

namespace fieldlens::render {

// gtest names the parameter with it (ADL: in ControlSource's namespace).
void PrintTo(ControlSource source, std::ostream* os) { *os << (source == ControlSource::Shader ? "shader" : "CPU grid"); }

namespace {

// The largest difference over every `stride`-th texel in each direction: absolute for P, relative
// to max(1, |m|) for the margin in cycles (docs/pitch-control.md "The grid and the GPU").
struct Comparison {
  double max_diff = 0;
  long compared = 0;
};
Comparison compare_with_cpu(const PitchControlInputs& in, const std::vector<float>& gpu, int w, int h, int stride) {
  Comparison out;
  const double cx = in.pitch_length / w, cy = in.pitch_width / h;
  for (int j = 0; j < h; j += stride)
    for (int i = 0; i < w; i += stride) {
      const model::Vec2 p{-in.pitch_length / 2 + (i + 0.5) * cx, -in.pitch_width / 2 + (j + 0.5) * cy};
      const double cpu = pitch_control_value(in, p);
      const double scale = in.field == ControlField::Dominance ? std::max(1.0, std::abs(cpu)) : 1.0;
      const double diff = std::abs(cpu - gpu[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + i]) / scale;
      out.max_diff = std::max(out.max_diff, diff);
      ++out.compared;
    }
  return out;
}

struct SampleShow {
  model::WorldState world;
  model::FieldGeometry field;
  model::PlayerTypes types;
};
SampleShow sample_show(int cycle) {
  const monitor::LoadResult sample = view::load_sample();
  const auto index = sample.timeline->index_of(cycle);
  if (!index) return {};
  const auto params = sample.timeline->params();
  return {sample.timeline->world(*index), params.geometry, params.player_types};
}

class PitchControlGpu : public WithEgl<::testing::TestWithParam<ControlSource>> {};
INSTANTIATE_TEST_SUITE_P(Sources, PitchControlGpu, ::testing::Values(ControlSource::Shader, ControlSource::CpuGrid),
                         [](const auto& info) { return info.param == ControlSource::Shader ? "Shader" : "CpuGrid"; });

TEST_P(PitchControlGpu, BothFieldsMatchTheCpuReferenceOnTheSampleGame) {
  const SampleShow show = sample_show(1135);
  ASSERT_EQ(std::count_if(show.world.players.begin(), show.world.players.end(),
                          [](const model::Player& p) { return p.on_pitch(); }),
            22);
  ASSERT_GT(show.types.size(), 1u) << "the sample has heterogeneous types";
  for (const ControlField field : {ControlField::Dominance, ControlField::PitchControl}) {
    SCOPED_TRACE(field == ControlField::Dominance ? "dominance" : "pitch control");
    PitchControlInputs in = pitch_control_inputs(show.world, show.field, show.types, field);
    ASSERT_EQ(in.runners.size(), 22u);
    PitchControlRenderer gpu(GetParam());
    if (field == ControlField::PitchControl) {  // the paused grid once (178k texels)
      ASSERT_TRUE(gpu.update(in));
      ASSERT_EQ(gpu.width(), 525);
      ASSERT_EQ(gpu.height(), 340);
      // Every 4th texel each way (the double-precision reference of all of them costs a second).
      const Comparison fine = compare_with_cpu(in, gpu.values(), gpu.width(), gpu.height(), 4);
      EXPECT_GT(fine.compared, 11000);
      EXPECT_LE(fine.max_diff, 1e-4);
    }
    // The playing grid, every texel.
    in.cell = kPitchControlCellPlaying;
    ASSERT_TRUE(gpu.update(in));
    ASSERT_EQ(gpu.width(), 263);
    const Comparison coarse = compare_with_cpu(in, gpu.values(), gpu.width(), gpu.height(), 1);
    EXPECT_EQ(coarse.compared, 263 * 170);
    EXPECT_LE(coarse.max_diff, 1e-4);
  }
}

TEST_P(PitchControlGpu, ASideOffThePitchAndTheRightSideAttackingMatchToo) {
  SampleShow show = sample_show(1135);
  for (model::Player& p : show.world.side_players(model::Side::Left))
    if (p.unum > 3) p.state = 0;
  PitchControlInputs in = pitch_control_inputs(show.world, show.field, show.types, ControlField::PitchControl);
  in.attacking = model::Side::Right;
  in.cell = kPitchControlCellPlaying;
  PitchControlRenderer gpu(GetParam());
  gpu.update(in);
  EXPECT_LE(compare_with_cpu(in, gpu.values(), gpu.width(), gpu.height(), 1).max_diff, 1e-4);
  for (model::Player& p : show.world.side_players(model::Side::Left)) p.state = 0;
  in = pitch_control_inputs(show.world, show.field, show.types, ControlField::Dominance);
  in.cell = kPitchControlCellPlaying;
  gpu.update(in);
  const std::vector<float>& values = gpu.values();
  EXPECT_LE(compare_with_cpu(in, values, gpu.width(), gpu.height(), 1).max_diff, 1e-4);
  EXPECT_LT(*std::max_element(values.begin(), values.end()), 0.0f);  // the right side is first everywhere
}

TEST_P(PitchControlGpu, RendersOnlyWhenItsInputsChange) {
  const SampleShow show = sample_show(1135);
  PitchControlInputs in = pitch_control_inputs(show.world, show.field, show.types, ControlField::PitchControl);
  in.cell = kPitchControlCellPlaying;
  PitchControlRenderer gpu(GetParam());
  EXPECT_TRUE(gpu.update(in));
  EXPECT_FALSE(gpu.update(in));
  in.runners[4].runner.position.x() += 1.0;
  EXPECT_TRUE(gpu.update(in));
  EXPECT_EQ(gpu.render_count(), 2);
}

// The two sources draw the same field: values within the reference's tolerance of each other, the
// colours within one step of 8 bits, the same boundary to a hundredth of a texel.
class PitchControlSources : public WithEgl<> {};
TEST_F(PitchControlSources, TheShaderAndTheCpuGridGiveTheSamePicture) {
  const SampleShow show = sample_show(1135);
  for (const ControlField field : {ControlField::Dominance, ControlField::PitchControl}) {
    SCOPED_TRACE(field == ControlField::Dominance ? "dominance" : "pitch control");
    PitchControlInputs in = pitch_control_inputs(show.world, show.field, show.types, field);
    in.cell = kPitchControlCellPlaying;
    PitchControlRenderer shader(ControlSource::Shader), cpu(ControlSource::CpuGrid);
    ASSERT_TRUE(shader.update(in));
    ASSERT_TRUE(cpu.update(in));
    ASSERT_EQ(shader.values().size(), cpu.values().size());
    double worst_value = 0;
    for (std::size_t k = 0; k < cpu.values().size(); ++k)
      worst_value = std::max(worst_value, std::abs(double(shader.values()[k]) - cpu.values()[k]) /
                                              std::max(1.0, std::abs(double(cpu.values()[k]))));
    EXPECT_LE(worst_value, 2e-4);
    const Rgba8Image& a = shader.colours();
    const Rgba8Image& b = cpu.colours();
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    int worst_colour = 0;
    for (std::size_t k = 0; k < a.pixels.size(); ++k) worst_colour = std::max(worst_colour, std::abs(a.pixels[k] - b.pixels[k]));
    EXPECT_LE(worst_colour, 1);
    ASSERT_EQ(shader.boundary().size(), cpu.boundary().size());
    EXPECT_GT(cpu.boundary().size(), 0u);
    // Every point of the CPU grid's boundary has one of the shader's within a hundredth of a texel.
    std::vector<model::Vec2> theirs;
    for (const ContourPath& path : shader.boundary()) theirs.insert(theirs.end(), path.points.begin(), path.points.end());
    double worst_point = 0;
    for (const ContourPath& path : cpu.boundary())
      for (const model::Vec2& p : path.points) {
        double nearest = 1e9;
        for (const model::Vec2& q : theirs) nearest = std::min(nearest, (p - q).norm());
        worst_point = std::max(worst_point, nearest);
      }
    EXPECT_LE(worst_point, 0.01 * in.cell);
  }
}

// P(the right side controls) at the texel holding `at`, as the GPU computed it.
double right_controls_at(const PitchControlRenderer& gpu, const PitchControlInputs& in, const model::Vec2& at) {
  const std::vector<float>& values = gpu.values();
  const int i = static_cast<int>((at.x() + in.pitch_length / 2) / (in.pitch_length / gpu.width()));
  const int j = static_cast<int>((at.y() + in.pitch_width / 2) / (in.pitch_width / gpu.height()));
  const double p = values[static_cast<std::size_t>(j) * static_cast<std::size_t>(gpu.width()) + i];
  return in.attacking == model::Side::Right ? p : 1 - p;
}

// Dragging a defender next to an attacker: the frame that shows him there computes the field for it.
TEST(PitchControlFrame, FollowsAWhatIfDragInTheSameFrame) {
  const monitor::LoadResult sample = view::load_sample();
  std::string error;
  auto headless = headless::HeadlessRenderer::create(640, 400, error);
  if (!headless) GTEST_SKIP() << "no headless EGL here: " << error;
  const view::TimelineSource source(sample.timeline);
  view::FrameStatus status;
  view::ViewState view;
  view.current = *sample.timeline->index_of(1135);
  view.show_ui = false;
  view.overlays = {};
  view.overlays.set(view::Overlay::PitchControl, true);
  headless->render(view, source, status, 2);
  const render::FieldRenderer& field = headless->renderer().field();
  const model::WorldState& world = source.world(view.current);
  // 4 m below the left side's 10, in the space he holds at 1135.
  const model::Vec2 to = world.player(model::Side::Left, 10).position + model::Vec2(0, 4);
  ASSERT_TRUE(field.last_pitch_control_inputs() && field.pitch_control());
  const double before = right_controls_at(*field.pitch_control(), *field.last_pitch_control_inputs(), to);
  EXPECT_LT(before, 0.3);

  const model::PlayerRef defender{model::Side::Right, 4};
  const model::Vec2 from = world.player(defender.side, defender.unum).position;
  view.what_if.begin_drag(model::ObjectRef::of(defender), from, world);
  view.what_if.drag_to(to);
  headless->frame(view, source, status);
  const auto& in = field.last_pitch_control_inputs();
  ASSERT_TRUE(in);
  const auto dragged = std::find_if(in->runners.begin(), in->runners.end(),
                                    [&](const model::SideRunner& r) { return r.player == defender; });
  ASSERT_NE(dragged, in->runners.end());
  EXPECT_LT((dragged->runner.position - to).norm(), 1e-9);
  const PitchControlRenderer& gpu = *field.pitch_control();
  EXPECT_LE(compare_with_cpu(*in, gpu.values(), gpu.width(), gpu.height(), 1).max_diff, 1e-4);
  EXPECT_GT(right_controls_at(gpu, *in, to), 0.7) << "before the drag " << before;
  view.what_if.end_drag();
}

// GL_LINEAR's arithmetic: texel centres at (k + 0.5) / size, clamped to the edge texels beyond.
TEST(BilinearStretch, InterpolatesBetweenTexelCentresAsGlLinearDoesAndMirrors) {
  Rgba8Image source{2, 2, {0, 0, 0, 255, 255, 255, 255, 255, 0, 0, 0, 255, 255, 255, 255, 255}};
  Rgba8Image out;
  stretch_bilinear(source, 0, 0, 1, 1, 4, 3, out);
  ASSERT_EQ(out.pixels.size(), 4u * 3u * 4u);
  const int expected[4] = {0, 64, 191, 255};  // u = 0.125 .. 0.875: -0.25 (clamped), 0.25, 0.75, 1.25
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(out.pixels[(j * 4 + i) * 4], expected[i], 1) << i << "," << j;
      EXPECT_EQ(out.pixels[(j * 4 + i) * 4 + 3], 255);
    }
  stretch_bilinear(source, 1, 0, 0, 1, 4, 1, out);  // u from 1 to 0: the other way round
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(out.pixels[i * 4], expected[3 - i], 1) << i;
  Rgba8Image column{1, 2, {10, 0, 0, 255, 210, 0, 0, 255}};
  stretch_bilinear(column, 0, 0, 1, 1, 1, 2, out);  // v = 0.25, 0.75: the two texel centres exactly
  EXPECT_EQ(out.pixels[0], 10);
  EXPECT_EQ(out.pixels[4], 210);
}

TEST(PitchControlInputs, AreEveryPlayerOnThePitchAndTheSideInPossession) {
  const SampleShow show = sample_show(1135);
  const PitchControlInputs in = pitch_control_inputs(show.world, show.field, show.types, ControlField::Dominance);
  ASSERT_EQ(in.runners.size(), 22u);
  EXPECT_EQ(in.runners.front().player, (model::PlayerRef{model::Side::Left, 1}));
  EXPECT_EQ(in.runners.back().player, (model::PlayerRef{model::Side::Right, 11}));
  EXPECT_EQ(in.attacking, model::attacking_side(show.world));
  // The readout names the player there first: at a player's own feet, himself.
  const model::Player& nine = show.world.player(model::Side::Right, 9);
  const PitchControlReadout r = pitch_control_readout(in, nine.position);
  ASSERT_TRUE(r.first);
  EXPECT_EQ(*r.first, nine.ref());
  EXPECT_EQ(r.arrival.right, 0.0);
  EXPECT_LT(r.value, 0.0);
}

TEST(PitchControlInputs, PitchControlIsBlueWhiteRedAndDominanceTheFirstSidesColour) {
  const ControlColours p = control_colours(ControlField::PitchControl, 1.0);
  EXPECT_GT(control_colour(p, 0).b, control_colour(p, 0).r);
  EXPECT_FLOAT_EQ(control_colour(p, 0.5).r, 0.969f);
  EXPECT_FLOAT_EQ(control_colour(p, 0.5).g, control_colour(p, 0.5).b);
  EXPECT_GT(control_colour(p, 1).r, control_colour(p, 1).b);
  EXPECT_FLOAT_EQ(control_colour(p, 2).r, control_colour(p, 1).r);  // clamped
  const ControlColours d = control_colours(ControlField::Dominance, 1.0);
  const Rgb left = control_colour(d, 10), right = control_colour(d, -10);  // yellow / red at full strength
  EXPECT_GT(left.g, 0.8f);
  EXPECT_LT(right.g, 0.3f);
  EXPECT_GT(right.r, 0.8f);
  EXPECT_LT(control_colour(d, 1).g, left.g);  // weaker nearer the boundary
}

}  // namespace
}  // namespace fieldlens::render
