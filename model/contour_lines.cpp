#include "model/contour_lines.h"

#include <array>

namespace model {
namespace {

// Corners of a square, counter-clockwise from (column, row): 0 (c, r), 1 (c+1, r),
// 2 (c+1, r+1), 3 (c, r+1); edge k joins corner k and k+1.
Vec2 on_edge(int edge, const std::array<Vec2, 4>& p, const std::array<double, 4>& v, double level) {
  const int i = edge, j = (edge + 1) % 4;
  const double t = v[i] == v[j] ? 0.5 : (level - v[i]) / (v[j] - v[i]);
  return p[i] + t * (p[j] - p[i]);
}

}  // namespace

std::vector<ContourSegment> contour_segments(const Eigen::ArrayXXf& values, const GridSpec& spec, double level) {
  std::vector<ContourSegment> out;
  const int rows = static_cast<int>(values.rows()), columns = static_cast<int>(values.cols());
  for (int c = 0; c + 1 < columns; ++c) {
    const double x0 = spec.cell_x(c), x1 = spec.cell_x(c + 1);
    for (int r = 0; r + 1 < rows; ++r) {
      const std::array<double, 4> v = {values(r, c), values(r, c + 1), values(r + 1, c + 1), values(r + 1, c)};
      int mask = 0;
      for (int k = 0; k < 4; ++k)
        if (v[k] >= level) mask |= 1 << k;
      if (mask == 0 || mask == 15) continue;
      const double y0 = spec.cell_y(r), y1 = spec.cell_y(r + 1);
      const std::array<Vec2, 4> p = {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
      const auto add = [&](int e1, int e2) { out.push_back({on_edge(e1, p, v, level), on_edge(e2, p, v, level)}); };
      // An edge is crossed when its two corners are on different sides of the level.
      const auto crossed = [&](int e) { return ((mask >> e) & 1) != ((mask >> ((e + 1) % 4)) & 1); };
      if (mask == 5 || mask == 10) {  // saddle: two opposite corners above
        const bool centre_above = (v[0] + v[1] + v[2] + v[3]) / 4 >= level;
        if ((mask == 5) == centre_above) {
          add(0, 1);
          add(2, 3);
        } else {
          add(3, 0);
          add(1, 2);
        }
        continue;
      }
      int first = -1;
      for (int e = 0; e < 4; ++e) {
        if (!crossed(e)) continue;
        if (first < 0) first = e;
        else add(first, e);
      }
    }
  }
  return out;
}

}  // namespace model
