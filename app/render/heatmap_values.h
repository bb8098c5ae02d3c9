#pragma once
// The heatmap's value (S, D or xG) at each cell of a grid over the pitch, on the CPU: S and D
// from the model's vectorised grid (model::ShootingGrid), xG from model::xg_grid. The texture
// (HeatmapRenderer) and the contour lines (HeatmapContours) both read it, so they agree.
#include <Eigen/Core>
#include <memory>

#include "app/render/heatmap_inputs.h"
#include "model/shooting_grid.h"

namespace fieldlens::render {

class HeatmapValues {
 public:
  HeatmapValues();
  ~HeatmapValues();
  // The values of `inputs` at columns x rows cells (pitch_grid): rows x columns, (y, x),
  // column-major, as ShootingGrid's arrays. Valid until the next call.
  const Eigen::ArrayXXf& compute(const HeatmapInputs& inputs, int columns, int rows);

 private:
  std::unique_ptr<model::ShootingGrid> grid_;  // kept while the size stays: it allocates once
  Eigen::ArrayXXf xg_;
};

}  // namespace fieldlens::render
