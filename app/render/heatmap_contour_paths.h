#pragma once
// The heatmap's contour segments joined into polylines and thinned for drawing while playing:
// llvmpipe pays per triangle, ImGui draws an anti-aliased line as one quad per segment, and a
// contour marched on a coarse grid is a chain of short, nearly collinear segments.
#include <vector>

#include "model/contour_lines.h"
#include "model/vec2.h"

namespace fieldlens::render {

struct ContourPath {
  std::vector<model::Vec2> points;  // at least 2; a closed path does not repeat its first point
  bool closed = false;
};

// Marching squares gives each crossing of a grid edge to the segments of both cells beside
// it: segments whose ends lie within `tolerance` of each other are joined there. Every
// segment is in exactly one path, in order.
std::vector<ContourPath> join_contour_segments(const std::vector<model::ContourSegment>& segments,
                                               double tolerance = 1e-7);

// Ramer-Douglas-Peucker: the points of `path` without those that lie within `tolerance` of the
// line between their kept neighbours (the ends, and a closed path's two farthest-apart points
// along it, are always kept).
ContourPath simplify_contour_path(const ContourPath& path, double tolerance);

}  // namespace fieldlens::render
