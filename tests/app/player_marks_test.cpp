// What O and V add to the frame: each side's offside line drawn in its team colour down the
// whole pitch at model::offside_line_x, and view-cone edges out from every player.
#include <gtest/gtest.h>

#include <cstdlib>

#include "app/headless/headless_renderer.h"
#include "app/view/game_loading.h"
#include "app/view/timeline_source.h"
#include "model/offside_line.h"

namespace fieldlens {
namespace {

// Pixels of the column at screen x (+-1) between the touch lines that differ from `before`,
// and of those, how many moved towards the team colour's green (yellow: up, red: down).
struct ColumnChange {
  int changed = 0;
  int towards = 0;
};
ColumnChange column_change(const headless::Image& before, const headless::Image& after, double x, double y0,
                           double y1, bool green_up) {
  ColumnChange c;
  for (int py = static_cast<int>(y0) + 2; py < static_cast<int>(y1) - 2; ++py) {
    bool changed = false, towards = false;
    for (int px = static_cast<int>(x) - 1; px <= static_cast<int>(x) + 1; ++px) {
      if (px < 0 || py < 0 || px >= before.width || py >= before.height) continue;
      const std::size_t i = (static_cast<std::size_t>(py) * before.width + px) * 4;
      if (before.rgba[i] == after.rgba[i] && before.rgba[i + 1] == after.rgba[i + 1] &&
          before.rgba[i + 2] == after.rgba[i + 2])
        continue;
      changed = true;
      towards |= green_up ? after.rgba[i + 1] > before.rgba[i + 1] : after.rgba[i + 1] < before.rgba[i + 1];
    }
    c.changed += changed;
    c.towards += towards;
  }
  return c;
}

long differing_pixels(const headless::Image& a, const headless::Image& b) {
  long n = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    if (a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] || a.rgba[i + 2] != b.rgba[i + 2]) ++n;
  return n;
}

class PlayerMarks : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    renderer_ = headless::HeadlessRenderer::create(1280, 800, error);
    if (!renderer_) GTEST_SKIP() << "no headless EGL here: " << error;
    sample_ = view::load_sample();
    ASSERT_GT(sample_.timeline->size(), 100u);
    source_ = std::make_unique<view::TimelineSource>(sample_.timeline);
    view_.show_ui = false;
    view_.current = 100;
  }
  headless::Image render() { return renderer_->render(view_, *source_, status_, 2); }

  std::unique_ptr<headless::HeadlessRenderer> renderer_;
  monitor::LoadResult sample_;
  std::unique_ptr<view::TimelineSource> source_;
  view::ViewState view_;
  view::FrameStatus status_;
};

TEST_F(PlayerMarks, OffsideLinesRunDownThePitchAtTheModelsX) {
  const headless::Image off = render();
  view_.show_offside_lines = true;
  const headless::Image on = render();
  const model::WorldState& world = renderer_->renderer().world();
  const view::FieldTransform t(renderer_->renderer().field_viewport(), source_->geometry(), view_.camera);
  const double half_width = source_->geometry().pitch_width / 2;
  for (model::Side side : {model::Side::Left, model::Side::Right}) {
    const double x = model::offside_line_x(world, side);
    const model::Vec2 top = t.to_screen({x, -half_width}), bottom = t.to_screen({x, half_width});
    const double y0 = std::min(top.y(), bottom.y()), y1 = std::max(top.y(), bottom.y());
    // Left's line is yellow (more green than the grass), right's red (less): render::team_colour.
    const ColumnChange c = column_change(off, on, top.x(), y0, y1, side == model::Side::Left);
    // Most of the pitch's height, less what players and the ball cover.
    EXPECT_GT(c.changed, 0.8 * (y1 - y0)) << "side " << model::side_char(side) << " x " << x;
    EXPECT_GT(c.towards, 0.8 * c.changed) << "side " << model::side_char(side);
  }
}

TEST_F(PlayerMarks, ViewConesAddTwoEdgesPerPlayer) {
  const headless::Image off = render();
  view_.show_view_cones = true;
  const headless::Image on = render();
  int players = 0;
  for (const model::Player& p : renderer_->renderer().world().players) players += p.on_pitch();
  ASSERT_EQ(players, 22);
  // Two 20 m edges a player, at about 9 px a metre: far more than a handful of pixels each.
  EXPECT_GT(differing_pixels(off, on), 22 * 2 * 60);
  view_.show_view_cones = false;
  EXPECT_EQ(differing_pixels(off, render()), 0);
}

}  // namespace
}  // namespace fieldlens
