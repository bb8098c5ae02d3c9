// The contours drawn while playing: the marched segments joined end to end into paths that
// keep every segment, then thinned so that no dropped point strays from the drawn line by more
// than the tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/render/heatmap_contour_paths.h"
#include "app/render/heatmap_contours.h"
#include "scene.h"

namespace fieldlens::render {
namespace {

double distance_to_segment(const model::Vec2& p, const model::Vec2& a, const model::Vec2& b) {
  const model::Vec2 ab = b - a;
  const double t = ab.squaredNorm() == 0 ? 0 : std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// The path's consecutive points (and its last and first, when closed) as segments.
std::vector<model::ContourSegment> edges_of(const ContourPath& path) {
  std::vector<model::ContourSegment> edges;
  for (std::size_t k = 1; k < path.points.size(); ++k) edges.push_back({path.points[k - 1], path.points[k]});
  if (path.closed) edges.push_back({path.points.back(), path.points.front()});
  return edges;
}

// Every segment is an edge of exactly one path (either way round), and every edge is a segment.
void expect_same_segments(const std::vector<model::ContourSegment>& segments, const std::vector<ContourPath>& paths) {
  std::vector<model::ContourSegment> edges;
  for (const ContourPath& path : paths) {
    ASSERT_GE(path.points.size(), 2u);
    const auto e = edges_of(path);
    edges.insert(edges.end(), e.begin(), e.end());
  }
  ASSERT_EQ(edges.size(), segments.size());
  std::vector<char> matched(edges.size(), 0);
  for (const model::ContourSegment& s : segments) {
    bool found = false;
    for (std::size_t k = 0; k < edges.size() && !found; ++k) {
      if (matched[k]) continue;
      const bool same = ((edges[k].a - s.a).norm() < 1e-6 && (edges[k].b - s.b).norm() < 1e-6) ||
                        ((edges[k].a - s.b).norm() < 1e-6 && (edges[k].b - s.a).norm() < 1e-6);
      if (same) {
        matched[k] = 1;
        found = true;
      }
    }
    EXPECT_TRUE(found) << s.a.transpose() << " - " << s.b.transpose();
  }
}

TEST(HeatmapContourPaths, TheAttacksContoursJoinIntoFewPathsThatKeepEverySegment) {
  auto in = heatmap_inputs(testing::attack_scene(), model::FieldGeometry{}, testing::three_types(), std::nullopt, 1.0);
  ASSERT_TRUE(in);
  in->cell = kHeatmapCellPlaying;
  HeatmapContours contours;
  ASSERT_TRUE(contours.update(*in, {0.01, 0.1}, 0.6));
  for (const ContourLine& line : contours.lines()) {
    ASSERT_GT(line.segments.size(), 10u) << line.level;
    expect_same_segments(line.segments, line.paths);
    // Joined, not left as pieces: each level here is one or two long lines.
    EXPECT_LE(line.paths.size(), 2u) << line.level;
  }
}

// A bump in the middle of the grid: its level line is one closed ring.
TEST(HeatmapContourPaths, ARingIsOneClosedPath) {
  model::GridSpec spec;
  spec.columns = 40;
  spec.rows = 30;
  Eigen::ArrayXXf values(spec.rows, spec.columns);
  for (int r = 0; r < spec.rows; ++r)
    for (int c = 0; c < spec.columns; ++c)
      values(r, c) = static_cast<float>(std::exp(-(std::pow(spec.cell_x(c), 2) + std::pow(spec.cell_y(r) * 1.5, 2)) / 400));
  const auto segments = model::contour_segments(values, spec, 0.5);
  ASSERT_GT(segments.size(), 20u);
  const auto paths = join_contour_segments(segments);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_TRUE(paths[0].closed);
  expect_same_segments(segments, paths);
}

// Every dropped point lies within the tolerance of the thinned line, which keeps the ends
// (open) or stays closed, and has fewer points when the path is smooth.
void expect_thinned_within(const ContourPath& path, double tolerance, std::size_t& kept) {
  const ContourPath thin = simplify_contour_path(path, tolerance);
  ASSERT_GE(thin.points.size(), 2u);
  EXPECT_EQ(thin.closed, path.closed);
  if (!path.closed) {
    EXPECT_EQ(thin.points.front(), path.points.front());
    EXPECT_EQ(thin.points.back(), path.points.back());
  }
  const auto edges = edges_of(thin);
  for (const model::Vec2& p : path.points) {
    double nearest = 1e9;
    for (const model::ContourSegment& e : edges) nearest = std::min(nearest, distance_to_segment(p, e.a, e.b));
    EXPECT_LE(nearest, tolerance + 1e-12) << p.transpose();
  }
  kept += thin.points.size();
}

TEST(HeatmapContourPaths, ThinningDropsOnlyPointsWithinTheTolerance) {
  // A quarter circle of radius 100 in 200 steps, open, and a whole one, closed.
  ContourPath arc, ring;
  ring.closed = true;
  for (int k = 0; k <= 200; ++k) {
    const double a = std::numbers::pi / 2 * k / 200;
    arc.points.push_back(100.0 * model::Vec2(std::cos(a), std::sin(a)));
    if (k < 200) ring.points.push_back(100.0 * model::Vec2(std::cos(4 * a), std::sin(4 * a)));
  }
  std::size_t kept = 0;
  expect_thinned_within(arc, 0.5, kept);
  EXPECT_LT(kept, arc.points.size() / 4);
  kept = 0;
  expect_thinned_within(ring, 0.5, kept);
  EXPECT_LT(kept, ring.points.size() / 2);
  EXPECT_GE(kept, 3u);
  // Collinear points go; with no tolerance a bend stays.
  const ContourPath line{{{0, 0}, {1, 1}, {2, 2}, {3, 3}}, false};
  EXPECT_EQ(simplify_contour_path(line, 1e-9).points.size(), 2u);
  const ContourPath bend{{{0, 0}, {1, 0}, {1, 1}}, false};
  EXPECT_EQ(simplify_contour_path(bend, 0.0).points.size(), 3u);
}

// On the real contours, at the screen tolerance the layer uses (as metres here).
TEST(HeatmapContourPaths, TheAttacksContoursThinToAFractionOfTheirPoints) {
  auto in = heatmap_inputs(testing::attack_scene(), model::FieldGeometry{}, testing::three_types(), std::nullopt, 1.0);
  ASSERT_TRUE(in);
  in->cell = kHeatmapCellPlaying;
  HeatmapContours contours;
  ASSERT_TRUE(contours.update(*in, {0.01, 0.1}, 0.6));
  std::size_t points = 0, kept = 0;
  for (const ContourLine& line : contours.lines())
    for (const ContourPath& path : line.paths) {
      points += path.points.size();
      expect_thinned_within(path, 0.05, kept);
    }
  EXPECT_LT(kept * 2, points);
}

}  // namespace
}  // namespace fieldlens::render
