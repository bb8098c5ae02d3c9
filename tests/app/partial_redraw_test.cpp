// Redrawing only what changed: which rectangles a change damages (pure logic over copied draw
// data), and frames drawn over the last one only there are the pixels of whole redraws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>

#include "app/headless/headless_renderer.h"
#include "app/render/dirty_region.h"
#include "app/render/field_layers.h"
#include "app/view/decision_series.h"
#include "app/view/game_loading.h"
#include "app/view/timeline_source.h"

namespace fieldlens {
namespace {

using render::PixelRect;

ImTextureID font() { return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(1)); }

ImDrawVert vertex(float x, float y, ImU32 colour = 0xffffffff) { return ImDrawVert{ImVec2(x, y), ImVec2(0, 0), colour}; }

// A 200x100 frame whose one list holds one command of the given triangles (three corners each).
render::FrameSnapshot frame(const std::vector<std::array<ImVec2, 3>>& triangles, ImTextureID texture = font()) {
  render::FrameSnapshot s;
  s.valid = true;
  s.width = 200;
  s.height = 100;
  render::DrawListCopy list;
  for (const auto& t : triangles)
    for (const ImVec2& p : t) {
      list.indices.push_back(static_cast<ImDrawIdx>(list.vertices.size()));
      list.vertices.push_back(vertex(p.x, p.y));
    }
  list.commands.push_back({ImVec4(0, 0, 200, 100), texture, 0, 0, static_cast<unsigned>(list.indices.size()), false});
  s.lists.push_back(std::move(list));
  return s;
}

std::array<ImVec2, 3> at(float x, float y) { return {ImVec2(x, y), ImVec2(x + 10, y), ImVec2(x, y + 10)}; }

bool covers(const std::vector<PixelRect>& rects, const PixelRect& r) {
  for (const PixelRect& d : rects)
    if (render::intersection(d, r) == r) return true;
  return false;
}

TEST(DirtyRegion, AMovedTriangleDamagesItsOldAndNewBoxOnly) {
  const auto before = frame({at(10, 10), at(100, 50), at(150, 20)});
  const auto after = frame({at(10, 10), at(120, 60), at(150, 20)});
  const auto damage = render::damage_between(before, after, font());
  ASSERT_TRUE(damage);
  EXPECT_TRUE(covers(*damage, {100, 50, 110, 60}));
  EXPECT_TRUE(covers(*damage, {120, 60, 130, 70}));
  long area = 0;
  for (const PixelRect& r : *damage) {
    area += r.area();
    EXPECT_TRUE(render::intersection(r, {10, 10, 20, 20}).empty()) << "the unmoved triangle is not redrawn";
  }
  EXPECT_LT(area, 40 * 40);

  const auto same = render::damage_between(before, before, font());
  ASSERT_TRUE(same);
  EXPECT_TRUE(same->empty());
}

TEST(DirtyRegion, AGrownTextDamagesOnlyBetweenTheSamePrefixAndSuffix) {
  // A triangle inserted in the middle shifts the later ones in the buffer; they did not move.
  const auto before = frame({at(10, 10), at(150, 20)});
  const auto after = frame({at(10, 10), at(80, 40), at(150, 20)});
  const auto damage = render::damage_between(before, after, font());
  ASSERT_TRUE(damage);
  ASSERT_EQ(damage->size(), 1u);
  EXPECT_TRUE(covers(*damage, {80, 40, 90, 50}));
  EXPECT_TRUE(render::intersection(damage->front(), {150, 20, 160, 30}).empty());
  EXPECT_TRUE(render::intersection(damage->front(), {10, 10, 20, 20}).empty());
}

// ImGui's PrimRect: corners a b c and a c d of an axis-aligned rectangle.
std::vector<std::array<ImVec2, 3>> rect(float x0, float y0, float x1, float y1) {
  const ImVec2 a(x0, y0), b(x1, y0), c(x1, y1), d(x0, y1);
  return {{a, b, c}, {a, c, d}};
}

TEST(DirtyRegion, AGrownBarDamagesOnlyBetweenItsOldAndNewEdge) {
  auto before = rect(10, 40, 100.5f, 44);
  auto after = rect(10, 40, 106.5f, 44);
  before.push_back(at(150, 20));
  after.push_back(at(150, 20));
  const auto damage = render::damage_between(frame(before), frame(after), font());
  ASSERT_TRUE(damage);
  ASSERT_EQ(damage->size(), 1u);
  EXPECT_TRUE(covers(*damage, {100, 40, 107, 44}));
  EXPECT_LE(damage->front().area(), 10 * 6) << "the bar's unchanged part is not redrawn";

  // A bar that moved down as a whole is both of its boxes; one that changed colour too.
  const auto moved = render::damage_between(frame(rect(10, 40, 100, 44)), frame(rect(10, 60, 100, 64)), font());
  ASSERT_TRUE(moved);
  EXPECT_TRUE(covers(*moved, {10, 40, 100, 44}));
  EXPECT_TRUE(covers(*moved, {10, 60, 100, 64}));
  auto recoloured = frame(rect(10, 40, 106.5f, 44));
  recoloured.lists[0].vertices[0].col = recoloured.lists[0].vertices[3].col = 0xff0000ff;
  const auto both = render::damage_between(frame(rect(10, 40, 100.5f, 44)), recoloured, font());
  ASSERT_TRUE(both);
  EXPECT_TRUE(covers(*both, {10, 40, 106, 44}));
}

TEST(DirtyRegion, WhatTheDrawDataDoesNotDescribeAsksForAFullRedraw) {
  const auto base = frame({at(10, 10)});
  auto resized = base;
  resized.width = 300;
  EXPECT_FALSE(render::damage_between(base, resized, font()));
  auto moved_pitch = base;
  moved_pitch.background.x1 = 5;
  EXPECT_FALSE(render::damage_between(base, moved_pitch, font()));
  // another texture (the heatmap's) may change its content under the same triangles
  const auto other = frame({at(10, 10)}, reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(7)));
  EXPECT_FALSE(render::damage_between(other, other, font()));
  EXPECT_FALSE(render::damage_between(render::FrameSnapshot{}, base, font()));
  auto bad = base;  // an index past the vertices
  bad.lists[0].indices[1] = 99;
  EXPECT_FALSE(render::damage_between(base, bad, font()));
}

// The partial redraw clears every rectangle before drawing into any, so the rectangles must
// not overlap, also where joining a pair made a box that reaches a third.
TEST(DirtyRegion, MergedRectanglesNeverOverlap) {
  // A and B join first (least waste); their box crosses C, which must then join too.
  const auto joined = render::merge_rects({{0, 0, 10, 10}, {30, 0, 40, 10}, {15, 5, 25, 40}}, 2);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_EQ(joined[0], (PixelRect{0, 0, 40, 40}));
  std::uint32_t seed = 12345;
  const auto next = [&](int n) { return static_cast<int>((seed = seed * 1664525u + 1013904223u) >> 8) % n; };
  for (int round = 0; round < 200; ++round) {
    std::vector<PixelRect> rects;
    for (int i = 0, n = 2 + next(40); i < n; ++i) {
      const int x = next(600), y = next(400);
      rects.push_back({x, y, x + 1 + next(60), y + 1 + next(60)});
    }
    const std::size_t limit = 1 + static_cast<std::size_t>(next(16));
    const auto merged = render::merge_rects(rects, limit);
    ASSERT_LE(merged.size(), limit);
    for (const PixelRect& r : rects) EXPECT_TRUE(std::any_of(merged.begin(), merged.end(), [&](const PixelRect& m) {
      return render::intersection(m, r) == r;
    })) << "round " << round << ": a rectangle's pixels are not all in one merged rectangle";
    for (std::size_t i = 0; i < merged.size(); ++i)
      for (std::size_t j = i + 1; j < merged.size(); ++j)
        ASSERT_TRUE(render::intersection(merged[i], merged[j]).empty()) << "round " << round;
  }
}

TEST(DirtyRegion, ChangedClipRectangleDamagesBothClips) {
  const auto before = frame({at(10, 10)});
  auto after = before;
  after.lists[0].commands[0].clip_rect = ImVec4(0, 0, 50, 50);
  const auto damage = render::damage_between(before, after, font());
  ASSERT_TRUE(damage);
  EXPECT_TRUE(covers(*damage, {0, 0, 200, 100}));
}

TEST(DirtyRegion, MergeJoinsOverlapsAndKeepsAtMostTheLimit) {
  const auto merged = render::merge_rects({{0, 0, 10, 10}, {5, 5, 20, 20}, {100, 100, 110, 110}}, 8);
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_TRUE(covers(merged, {0, 0, 20, 20}));
  EXPECT_TRUE(covers(merged, {100, 100, 110, 110}));
  const auto one = render::merge_rects({{0, 0, 10, 10}, {50, 0, 60, 10}, {200, 200, 210, 210}}, 2);
  ASSERT_EQ(one.size(), 2u);
  EXPECT_TRUE(covers(one, {0, 0, 60, 10}));  // the nearer pair joined, the far one kept alone
  EXPECT_TRUE(covers(one, {200, 200, 210, 210}));
}

// Hundreds of small changes in a few places (a playing frame with the decisions on: arrows and
// labels round the players, the side panel's numbers, the timeline's cursor) stay near their
// pixels: at most the limit of disjoint rectangles, every changed pixel in one, and not the
// frame's whole box (what merge_rects gave above 256 rectangles: ~1 M pixels each show).
TEST(DirtyRegion, ManyScatteredChangesStayNearTheirPixels) {
  constexpr int kWidth = 1280, kHeight = 800;
  std::uint32_t seed = 777;
  const auto next = [&](int n) { return static_cast<int>((seed = seed * 1664525u + 1013904223u) >> 8) % n; };
  const std::vector<PixelRect> places{{120, 90, 220, 150},  {500, 300, 620, 380}, {760, 520, 840, 600},
                                      {1010, 40, 1270, 700}, {100, 760, 1200, 790}};
  for (const std::size_t count : {65u, 300u, 1200u}) {
    std::vector<PixelRect> rects;
    for (std::size_t i = 0; i < count; ++i) {
      const PixelRect& p = places[i % places.size()];
      const int x = p.x0 + next(p.x1 - p.x0 - 12), y = p.y0 + next(p.y1 - p.y0 - 8);
      rects.push_back({x, y, x + 2 + next(10), y + 2 + next(6)});
    }
    const auto merged = render::merge_rects(rects, 16);
    ASSERT_LE(merged.size(), 16u) << count;
    std::vector<unsigned char> changed(kWidth * kHeight, 0), drawn(kWidth * kHeight, 0);
    const auto paint = [&](const PixelRect& r, std::vector<unsigned char>& into) {
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) into[static_cast<std::size_t>(y * kWidth + x)] = 1;
    };
    for (const PixelRect& r : rects) paint(r, changed);
    long merged_area = 0;
    for (const PixelRect& r : merged) paint(r, drawn), merged_area += r.area();
    long changed_area = 0, missed = 0;
    for (std::size_t i = 0; i < changed.size(); ++i) changed_area += changed[i], missed += changed[i] && !drawn[i];
    EXPECT_EQ(missed, 0) << count << " rectangles: changed pixels left out";
    for (std::size_t i = 0; i < merged.size(); ++i)
      for (std::size_t j = i + 1; j < merged.size(); ++j)
        EXPECT_TRUE(render::intersection(merged[i], merged[j]).empty()) << count;
    // The places' own area bounds what any merge near the changes needs.
    long places_area = 0;
    for (const PixelRect& p : places) places_area += p.area();
    EXPECT_LE(merged_area, places_area + places_area / 2)
        << count << " rectangles: " << changed_area << " changed pixels redrawn as " << merged_area;
  }
}

TEST(DirtyRegion, ScissorBoxIsWhatTheOpenGl3BackendCuts) {
  // backend: x = int(10.5) = 10, w = int(89.7) = 89; GL y = int(100 - 60.2) = 39, h = int(40.1) = 40
  EXPECT_EQ(render::scissor_box(ImVec4(10.5f, 20.1f, 100.2f, 60.2f), 100), (PixelRect{10, 21, 99, 61}));
  EXPECT_TRUE(render::scissor_box(ImVec4(10, 10, 10, 50), 100).empty());
}

// Drawn as the window draws: no static field cache, and with `partial`, each frame only
// where it changed.
std::unique_ptr<headless::HeadlessRenderer> window_like_renderer(bool partial, std::string& error) {
  auto r = headless::HeadlessRenderer::create(640, 400, error);
  if (!r) return r;
  r->renderer().use_static_field_cache(false);
  r->set_partial_redraw(partial);
  return r;
}

// A renderer drawing whole frames and one drawing only what changed, over the bundled sample.
class PartialRedraw : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    whole = window_like_renderer(false, error);
    if (!whole) GTEST_SKIP() << "no headless EGL here: " << error;
    partial = window_like_renderer(true, error);
    ASSERT_TRUE(partial) << error;
    ASSERT_GT(sample.timeline->size(), 30u);
  }

  std::unique_ptr<headless::HeadlessRenderer> whole, partial;
  const monitor::LoadResult sample = view::load_sample();
  const std::shared_ptr<view::TimelineSource> shared_source = std::make_shared<view::TimelineSource>(sample.timeline);
  const view::TimelineSource& source = *shared_source;
  view::FrameStatus status;
};

// The window's case: the sample played show by show (players, ball, scoreboard, timeline
// cursor and bar, the decision strip's cursor move), a zoom, a selection; each frame drawn
// over the last only where it changed.
TEST_F(PartialRedraw, FramesDrawnOnlyWhereTheyChangedAreTheWholeRedrawsPixels) {
  status.source_label = "sample";
  const auto formations = render::formations_for(view::ViewState{});
  ASSERT_TRUE(formations);
  const view::DecisionSeries decisions(shared_source, view::SeriesConfig{*formations, {}});
  ASSERT_TRUE(decisions.wait_for(source.size(), 30000));
  status.decisions = &decisions;
  view::ViewState a, b;
  a.show_stamina = b.show_stamina = true;
  whole->render(a, source, status, 2);
  partial->render(b, source, status, 2);
  const long frame_area = 640L * 400L;
  long smallest = frame_area;
  for (std::size_t i = 1; i <= 24; ++i) {
    a.current = b.current = i;
    if (i == 8) {
      a.camera = view::zoom_about(a.camera, whole->renderer().field_viewport(), source.geometry(), {300, 200}, 1.4);
      b.camera = a.camera;
    }
    if (i == 16) a.selected = b.selected = model::PlayerRef{model::Side::Left, 9};
    whole->frame(a, source, status);
    partial->frame(b, source, status);
    long drawn = 0;
    for (const PixelRect& r : partial->last_drawn_rects()) drawn += r.area();
    if (i != 8) smallest = std::min(smallest, drawn);
    const headless::Image full = whole->read_pixels();
    const headless::Image part = partial->read_pixels();
    ASSERT_EQ(full.rgba.size(), part.rgba.size());
    ASSERT_TRUE(full.rgba == part.rgba) << "show " << i << " differs";
  }
  EXPECT_LT(smallest, frame_area / 2) << "one show's step should redraw well under half the frame";
  partial->frame(b, source, status);  // nothing changed
  EXPECT_TRUE(partial->last_drawn_rects().empty());
}

// With the heatmap on (the window's path: no static field cache), a show's step changes the
// heatmap under the pitch, so the pitch is redrawn where its texels changed, not the rest of the frame; a
// change over an unchanged heatmap (the stamina bars) redraws only its rectangles, over the
// heatmap's copy, not the grass. Either way the pixels are the whole redraw's.
TEST_F(PartialRedraw, WithTheHeatmapOnTheFramesAreTheWholeRedrawsPixels) {
  view::ViewState a;
  a.overlays.set(view::Overlay::Heatmap, true);
  a.selected = model::PlayerRef{model::Side::Left, 9};
  view::ViewState b = a;
  whole->render(a, source, status, 2);
  partial->render(b, source, status, 2);
  const long frame_area = 640L * 400L;
  for (int step = 1; step <= 4; ++step) {
    if (step <= 2) a.current = b.current = static_cast<std::size_t>(step);  // the heatmap changes
    else a.show_stamina = b.show_stamina = step == 3;                       // only the bars do
    whole->frame(a, source, status);
    partial->frame(b, source, status);
    long drawn = 0;
    for (const PixelRect& r : partial->last_drawn_rects()) drawn += r.area();
    const PixelRect pitch = pitch_pixels(partial->renderer().field().background());
    if (step <= 2) {
      EXPECT_GT(drawn, 0) << "step " << step;
      EXPECT_LE(pitch.area(), frame_area);
      EXPECT_LT(drawn, frame_area) << "step " << step << ": the margin, panels and timeline need no redraw";
    }
    else EXPECT_LT(drawn, frame_area / 4) << "step " << step;
    ASSERT_TRUE(whole->read_pixels().rgba == partial->read_pixels().rgba) << "step " << step << " differs";
  }
}

// Playing, a show changes the heatmap's values only near the players that moved: only those
// texels' pixels are redrawn (their linear filter's neighbours included), with the camera
// either way round, and the pixels are still the whole redraw's.
TEST_F(PartialRedraw, PlayingTheHeatmapRedrawsItsChangedTexelsOnly) {
  for (const bool swapped : {false, true}) {
    view::ViewState a;
    a.overlays.set(view::Overlay::Heatmap, true);
    a.playing = true;
    a.camera.swapped = swapped;
    a.current = 40;
    view::ViewState b = a;
    whole->render(a, source, status, 2);
    partial->render(b, source, status, 2);
    long fewest = std::numeric_limits<long>::max();
    for (std::size_t show = 41; show <= 52; ++show) {
      a.current = b.current = show;
      whole->frame(a, source, status);
      partial->frame(b, source, status);
      long drawn = 0;
      for (const PixelRect& r : partial->last_drawn_rects()) drawn += r.area();
      fewest = std::min(fewest, drawn);
      ASSERT_TRUE(whole->read_pixels().rgba == partial->read_pixels().rgba) << "show " << show << " swapped " << swapped;
    }
    const PixelRect pitch = pitch_pixels(partial->renderer().field().background());
    EXPECT_LT(fewest, pitch.area() * 3 / 4) << "swapped " << swapped << ": some show should redraw well under the pitch";
  }
}

}  // namespace
}  // namespace fieldlens
