#pragma once
// Level lines of a field sampled on a grid (ShootingGrid's layout), by marching squares:
// the heatmap's contour lines at chosen values of S or D.
#include <vector>

#include <Eigen/Core>

#include "model/shooting_grid.h"
#include "model/vec2.h"

namespace model {

struct ContourSegment {
  Vec2 a, b;
};

// The segments where the field crosses `level`, between the cell centres of `spec` (values
// rows x columns = (y, x)); each end lies on an edge between two neighbouring samples, placed
// by linear interpolation, so the field interpolated there equals `level`. A saddle cell is
// decided by the mean of its four samples.
std::vector<ContourSegment> contour_segments(const Eigen::ArrayXXf& values, const GridSpec& spec, double level);

}  // namespace model
