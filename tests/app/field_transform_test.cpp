#include <gtest/gtest.h>

#include "app/view/field_transform.h"

namespace fieldlens::view {
namespace {

const model::FieldGeometry kField{};
const Viewport kViewport{{0, 20}, {1150, 780}};  // 1150 / 115 = 10 px/m, 780 / 78 = 10

void expect_near(const model::Vec2& a, const model::Vec2& b, double tol = 1e-9) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
}

TEST(FieldTransform, FitPutsTheCentreSpotInTheMiddleAndYDown) {
  const FieldTransform t(kViewport, kField, FieldCamera{});
  EXPECT_DOUBLE_EQ(t.pixels_per_metre(), 10.0);
  expect_near(t.to_screen({0, 0}), {575, 410});
  // Positive y (bottom touch line) is lower on screen; positive x is right.
  expect_near(t.to_screen({52.5, 34}), {575 + 525, 410 + 340});
  expect_near(t.to_screen({-52.5, -34}), {575 - 525, 410 - 340});
}

TEST(FieldTransform, RoundTripsAtSeveralZoomAndPanStates) {
  for (const double zoom : {0.5, 1.0, 2.5, 13.0})
    for (const model::Vec2& centre : {model::Vec2(0, 0), model::Vec2(30, -12), model::Vec2(-52.5, 34)})
      for (const bool swapped : {false, true}) {
        const FieldTransform t(kViewport, kField, FieldCamera{zoom, centre, swapped});
        for (const model::Vec2& p : {model::Vec2(1, 2), model::Vec2(-40, 30), model::Vec2(52.5, -7.01)})
          expect_near(t.to_field(t.to_screen(p)), p, 1e-9);
        expect_near(t.to_screen(centre), kViewport.centre());
        EXPECT_DOUBLE_EQ(t.pixels_per_metre(), 10.0 * zoom);
      }
}

TEST(FieldTransform, SideSwapTurnsThePictureRound) {
  const FieldTransform t(kViewport, kField, swap_sides(FieldCamera{}));
  expect_near(t.to_screen({52.5, 34}), {575 - 525, 410 - 340});
  EXPECT_NEAR(t.screen_angle_rad(0), 3.14159265358979, 1e-12);
  EXPECT_TRUE(swap_sides(swap_sides(FieldCamera{})) == FieldCamera{});
}

TEST(FieldTransform, ZoomAboutKeepsThePointUnderTheCursor) {
  FieldCamera camera{1.0, {5, -3}, false};
  for (const bool swapped : {false, true}) {
    camera.swapped = swapped;
    const model::Vec2 cursor{900, 200};
    const model::Vec2 before = FieldTransform(kViewport, kField, camera).to_field(cursor);
    const FieldCamera zoomed = zoom_about(camera, kViewport, kField, cursor, 2.0);
    EXPECT_DOUBLE_EQ(zoomed.zoom, 2.0);
    expect_near(FieldTransform(kViewport, kField, zoomed).to_field(cursor), before, 1e-9);
  }
}

TEST(FieldTransform, ZoomIsClamped) {
  const FieldCamera far = zoom_about(FieldCamera{}, kViewport, kField, {10, 30}, 1e6);
  EXPECT_DOUBLE_EQ(far.zoom, kMaxZoom);
  const FieldCamera near = zoom_about(FieldCamera{}, kViewport, kField, {10, 30}, 1e-6);
  EXPECT_DOUBLE_EQ(near.zoom, kMinZoom);
}

TEST(FieldTransform, PanMovesThePictureWithTheDrag) {
  for (const bool swapped : {false, true}) {
    const FieldCamera camera{3.0, {10, 10}, swapped};
    const model::Vec2 p{12, 8};
    const model::Vec2 s0 = FieldTransform(kViewport, kField, camera).to_screen(p);
    const FieldCamera moved = pan(camera, kViewport, kField, {40, -25});
    expect_near(FieldTransform(kViewport, kField, moved).to_screen(p), s0 + model::Vec2(40, -25), 1e-9);
  }
}

TEST(FieldTransform, FitResetsZoomAndPanButKeepsTheSwap) {
  const FieldCamera fitted = fit(FieldCamera{7, {20, 20}, true});
  EXPECT_DOUBLE_EQ(fitted.zoom, 1.0);
  expect_near(fitted.centre, {0, 0});
  EXPECT_TRUE(fitted.swapped);
}

}  // namespace
}  // namespace fieldlens::view
