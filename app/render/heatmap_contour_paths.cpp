#include "app/render/heatmap_contour_paths.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>

namespace fieldlens::render {
namespace {

// A segment end: segment index * 2 + (0: a, 1: b).
int other_end(int end) { return end ^ 1; }

std::uint64_t key_of(const model::Vec2& p, double tolerance) {
  const auto q = [&](double v) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::llround(v / tolerance))); };
  return q(p.x()) * 0x9E3779B97F4A7C15ull ^ q(p.y());
}

double distance_to_segment(const model::Vec2& p, const model::Vec2& a, const model::Vec2& b) {
  const model::Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 == 0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Marks the points of [first, last] to keep (first and last already are).
void keep_far_points(const std::vector<model::Vec2>& points, std::size_t first, std::size_t last, double tolerance,
                     std::vector<char>& keep) {
  std::vector<std::pair<std::size_t, std::size_t>> stack{{first, last}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    double farthest = -1;
    std::size_t at = i;
    for (std::size_t k = i + 1; k < j; ++k) {
      const double d = distance_to_segment(points[k], points[i], points[j]);
      if (d > farthest) {
        farthest = d;
        at = k;
      }
    }
    if (farthest <= tolerance) continue;
    keep[at] = 1;
    stack.push_back({i, at});
    stack.push_back({at, j});
  }
}

}  // namespace

std::vector<ContourPath> join_contour_segments(const std::vector<model::ContourSegment>& segments, double tolerance) {
  const auto point = [&](int end) -> const model::Vec2& {
    const model::ContourSegment& s = segments[static_cast<std::size_t>(end / 2)];
    return end % 2 == 0 ? s.a : s.b;
  };
  // The ends at each (rounded) point; a crossing is shared by at most two segments.
  std::unordered_map<std::uint64_t, std::vector<int>> ends;
  ends.reserve(segments.size() * 2);
  for (int end = 0; end < static_cast<int>(segments.size() * 2); ++end) ends[key_of(point(end), tolerance)].push_back(end);
  const auto partner = [&](int end, const std::vector<char>& used) {
    const auto at = ends.find(key_of(point(end), tolerance));
    if (at == ends.end()) return -1;
    for (const int other : at->second)
      if (!used[static_cast<std::size_t>(other / 2)] && (point(other) - point(end)).norm() <= tolerance) return other;
    return -1;
  };
  std::vector<char> used(segments.size(), 0);
  std::vector<ContourPath> paths;
  for (std::size_t first = 0; first < segments.size(); ++first) {
    if (used[first]) continue;
    used[first] = 1;
    // Forward from b, then backward from a.
    std::vector<model::Vec2> forward{segments[first].a, segments[first].b};
    for (int end = static_cast<int>(first) * 2 + 1, next; (next = partner(end, used)) >= 0;) {
      used[static_cast<std::size_t>(next / 2)] = 1;
      end = other_end(next);
      forward.push_back(point(end));
    }
    std::vector<model::Vec2> backward;
    for (int end = static_cast<int>(first) * 2, next; (next = partner(end, used)) >= 0;) {
      used[static_cast<std::size_t>(next / 2)] = 1;
      end = other_end(next);
      backward.push_back(point(end));
    }
    ContourPath path;
    path.points.assign(backward.rbegin(), backward.rend());
    path.points.insert(path.points.end(), forward.begin(), forward.end());
    if (path.points.size() > 3 && (path.points.front() - path.points.back()).norm() <= tolerance) {
      path.points.pop_back();
      path.closed = true;
    }
    paths.push_back(std::move(path));
  }
  return paths;
}

ContourPath simplify_contour_path(const ContourPath& path, double tolerance) {
  if (path.points.size() <= 2) return path;
  std::vector<model::Vec2> p = path.points;
  if (path.closed) p.push_back(p.front());  // round to the start: both ends are the same point
  const std::size_t last = p.size() - 1;
  std::vector<char> keep(p.size(), 0);
  keep[0] = keep[last] = 1;
  if (path.closed) {
    // Thin the two halves either side of the point farthest from the start.
    std::size_t split = 1;
    for (std::size_t k = 2; k < last; ++k)
      if ((p[k] - p[0]).squaredNorm() > (p[split] - p[0]).squaredNorm()) split = k;
    keep[split] = 1;
    keep_far_points(p, 0, split, tolerance, keep);
    keep_far_points(p, split, last, tolerance, keep);
  } else {
    keep_far_points(p, 0, last, tolerance, keep);
  }
  ContourPath out;
  out.closed = path.closed;
  for (std::size_t k = 0; k < (path.closed ? last : p.size()); ++k)
    if (keep[k]) out.points.push_back(p[k]);
  return out;
}

}  // namespace fieldlens::render
