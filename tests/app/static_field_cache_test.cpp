// The static field cache (margin, grass and pitch lines drawn once into a texture): the
// frames it gives are the pixels of the uncached path, and it redraws only when the pitch
// would look different (here: a zoom), not when only the players move.
#include <gtest/gtest.h>


#include "app/headless/headless_renderer.h"
#include "app/headless/image.h"
#include "app/render/heatmap_inputs.h"
#include "app/render/static_field_cache.h"
#include "app/view/game_loading.h"
#include "app/view/timeline_source.h"

namespace fieldlens {
namespace {

std::unique_ptr<headless::HeadlessRenderer> make(bool cached, std::string& error) {
  auto r = headless::HeadlessRenderer::create(640, 400, error);
  if (r) r->renderer().use_static_field_cache(cached);
  return r;
}

// Every overlay but dominance and pitch control, which take the heatmap's place under the pitch.
view::OverlaySet heatmap_and_model_overlays() {
  view::OverlaySet set;
  for (std::size_t i = 0; i < view::kOverlayNames.size(); ++i) set.on[i] = true;
  set.set(view::Overlay::Dominance, false);
  set.set(view::Overlay::PitchControl, false);
  return set;
}

// Two renderers of the bundled sample, one with the cache and one without, to compare.
class StaticFieldCache : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    cached = make(true, error);
    if (!cached) GTEST_SKIP() << "no headless EGL here: " << error;
    direct = make(false, error);
    ASSERT_TRUE(direct) << error;
    ASSERT_GT(sample.timeline->size(), 60u);
  }

  // How many pixels of the cached frame of `view` are more than 8 off the uncached frame's.
  long pixels_off_uncached(view::ViewState& view) {
    view::ViewState same = view;
    const headless::Image with_cache = cached->render(view, source, status, 2);
    const headless::Image without = direct->render(same, source, status, 2);
    return headless::compare_images(without, with_cache, 8).differing;
  }
  static constexpr long kFramePixels = 640 * 400;

  std::unique_ptr<headless::HeadlessRenderer> cached, direct;
  const monitor::LoadResult sample = view::load_sample();
  const view::TimelineSource source{sample.timeline};
  view::FrameStatus status;
};

TEST_F(StaticFieldCache, SamePixelsAsDrawingThePitchEachFrameAndRedrawnOnlyWhenThePitchChanges) {
  status.source_label = "sample";
  view::ViewState a, b;
  a.show_stamina = b.show_stamina = true;
  for (std::size_t i = 0; i < 40; i += 13) {
    a.current = b.current = i;
    const headless::Image with_cache = cached->render(a, source, status, 2);
    const headless::Image without = direct->render(b, source, status, 2);
    ASSERT_EQ(with_cache.rgba.size(), without.rgba.size());
    EXPECT_TRUE(with_cache.rgba == without.rgba) << "show " << i << " differs";
  }
  ASSERT_NE(cached->renderer().static_field(), nullptr);
  EXPECT_EQ(direct->renderer().static_field(), nullptr);
  EXPECT_EQ(cached->renderer().static_field()->redraws(), 1);  // players moved, the pitch did not

  a.camera = view::zoom_about(a.camera, cached->renderer().field_viewport(), source.geometry(), {320, 200}, 1.5);
  b.camera = a.camera;
  const headless::Image zoomed = cached->render(a, source, status, 2);
  EXPECT_TRUE(zoomed.rgba == direct->render(b, source, status, 2).rgba);
  EXPECT_EQ(cached->renderer().static_field()->redraws(), 2);

  // Paused, the heatmap (under the pitch lines) and the overlays drawn before the players
  // join the cache, with the same pixels.
  a.overlays = heatmap_and_model_overlays();
  a.selected = model::PlayerRef{model::Side::Left, 9};
  b.overlays = a.overlays;
  b.selected = a.selected;
  EXPECT_TRUE(cached->render(a, source, status, 2).rgba == direct->render(b, source, status, 2).rgba);
  EXPECT_NE(cached->renderer().static_field(), nullptr);
}

// Playing with the heatmap, whose values change every show, the heatmap is laid under the
// cache's pixels (pitch lines, zones, the goal's arcs, gradient, legend, drawn once onto a
// transparent pitch) in one pass: the frames look like those that draw every triangle over the
// heatmap of each show, and the cache holds still while the shows go by (but for the gradient
// grid, which turns to the other side when the ball changes hands).
TEST_F(StaticFieldCache, PlayingTheHeatmapLaysItUnderTheCachedOverlays) {
  view::ViewState a;
  a.show_side_panel = false;  // the whole field's width
  a.overlays = heatmap_and_model_overlays();
  a.selected = model::PlayerRef{model::Side::Left, 9};
  a.playing = true;  // the renderer does not advance playback itself: the shows are set below
  a.current = 20;
  cached->render(a, source, status, 2);
  ASSERT_NE(cached->renderer().static_field(), nullptr);
  const int before = cached->renderer().static_field()->redraws();
  int defender_changes = 0;
  model::Side defending = render::defending_side(cached->renderer().world(), a.selected);
  for (std::size_t i = 33; i < 60; i += 13) {
    a.current = i;
    const model::Side now = render::defending_side(source.world(i), a.selected);
    defender_changes += now != defending;
    defending = now;
    // The premultiplied cache rounds to 8 bits once more than the direct blend; only where a
    // moving line crosses a cached one is the order (so the blend) different. 0.2 %: the
    // whole field shows now (the inspector floated over a corner of it before the docked layout).
    EXPECT_LT(pixels_off_uncached(a), kFramePixels / 500) << "show " << i;
  }
  EXPECT_LT(defender_changes, 3);
  EXPECT_EQ(cached->renderer().static_field()->redraws(), before + defender_changes);
  // Turned round, and zoomed in so that the pitch is cut by the view's edges.
  a.camera = view::swap_sides(a.camera);
  for (const double zoom : {1.0, 2.5}) {
    a.camera = view::zoom_about(a.camera, cached->renderer().field_viewport(), source.geometry(), {400, 150}, zoom);
    EXPECT_LT(pixels_off_uncached(a), kFramePixels / 1000) << "zoom " << zoom;
  }
}

// Playing without the heatmap, what does not move with the world (here the zones of the
// selected player's formation) stays in the cache while the players, the shooter's arc and the
// trust links are drawn over it: the cache takes the zones in once, then holds still as the
// shows go by, and the frames look like the uncached ones.
TEST_F(StaticFieldCache, PlayingKeepsTheOverlaysThatDoNotMoveCached) {
  view::ViewState a;
  a.playing = true;  // the renderer does not advance playback itself: the shows are set below
  a.selected = model::PlayerRef{model::Side::Left, 9};
  a.overlays.set(view::Overlay::Arcs, true);
  a.overlays.set(view::Overlay::Trust, true);
  cached->render(a, source, status, 2);
  ASSERT_NE(cached->renderer().static_field(), nullptr);
  const int before = cached->renderer().static_field()->redraws();
  a.overlays.set(view::Overlay::Zones, true);
  cached->render(a, source, status, 2);
  EXPECT_EQ(cached->renderer().static_field()->redraws(), before + 1);  // the zones joined it
  for (std::size_t i = 13; i < 40; i += 13) {
    a.current = i;
    // Only where a moving line crosses a cached one is the order (so the blend) different.
    EXPECT_LT(pixels_off_uncached(a), kFramePixels / 1000) << "show " << i;
  }
  EXPECT_EQ(cached->renderer().static_field()->redraws(), before + 1);  // the players moved, the zones did not
}

// Paused with every overlay on, a frame whose world and view are the last frame's keeps the
// list of the layers the cache holds instead of drawing it again; anything those layers read
// that changes (the show, a what-if edit, the selection, the camera, a parameter, the
// contour levels, an overlay) draws it again, and every frame has the pixels of a renderer
// that draws everything each frame.
TEST_F(StaticFieldCache, AStillFrameKeepsTheCachedLayersAndAnyChangeRedrawsThem) {
  view::ViewState a;
  a.overlays = heatmap_and_model_overlays();
  a.selected = model::PlayerRef{model::Side::Left, 9};
  a.current = 30;
  const auto expect_same_pixels = [&](const char* step) {
    view::ViewState b = a;
    const headless::Image with_cache = cached->render(a, source, status, 1);
    EXPECT_TRUE(with_cache.rgba == direct->render(b, source, status, 1).rgba) << step;
  };
  expect_same_pixels("first");
  const int drawn = cached->renderer().cached_layers_drawn();
  expect_same_pixels("the same again");
  cached->render(a, source, status, 3);
  EXPECT_EQ(cached->renderer().cached_layers_drawn(), drawn);  // nothing changed: kept

  int changes = 0;
  const auto change = [&](const char* step, const auto& edit) {
    edit();
    expect_same_pixels(step);
    ++changes;
    EXPECT_EQ(cached->renderer().cached_layers_drawn(), drawn + changes) << step;
  };
  change("another show", [&] { a.current = 31; });
  change("a what-if edit", [&] {
    const model::Vec2 at = source.world(31).player(model::Side::Right, 4).position;
    a.what_if.begin_drag(model::ObjectRef::of(model::PlayerRef{model::Side::Right, 4}), at, source.world(31));
    a.what_if.drag_to(at + model::Vec2(3.0, -2.0));
    a.what_if.end_drag();
  });
  change("another player selected", [&] { a.selected = model::PlayerRef{model::Side::Left, 7}; });
  change("zoomed", [&] {
    a.camera = view::zoom_about(a.camera, cached->renderer().field_viewport(), source.geometry(), {300, 200}, 1.3);
  });
  change("another shoot threshold", [&] { a.params.shoot_threshold = 0.4; });
  change("other contour levels", [&] { a.overlay_options.contour_levels = {0.05}; });
  change("zones off", [&] { a.overlays.set(view::Overlay::Zones, false); });
}

}  // namespace
}  // namespace fieldlens
