#include "app/render/heatmap_contours.h"

#include <algorithm>
#include <cmath>
#include <utility>


namespace fieldlens::render {

double contour_cell(const HeatmapInputs& in) {
  return in.cell >= kHeatmapCellPlaying ? std::max(in.cell, kContourCellPlaying) : std::max(in.cell, kContourCellMin);
}

bool HeatmapContours::update(const HeatmapInputs& in, const std::vector<double>& levels, double threshold) {
  if (last_inputs_ && *last_inputs_ == in && last_levels_ == levels && last_threshold_ == threshold) return false;
  const double cell = contour_cell(in);
  const int columns = std::clamp(static_cast<int>(std::lround(in.pitch_length / cell)), 2, 2048);
  const int rows = std::clamp(static_cast<int>(std::lround(in.pitch_width / cell)), 2, 2048);
  std::vector<std::pair<double, bool>> wanted;
  for (const double level : levels) wanted.push_back({level, false});
  if (!in.defensive && !in.xg) wanted.push_back({threshold, true});  // the model's own rule: S only
  const Eigen::ArrayXXf& values = values_.compute(in, columns, rows);
  const model::GridSpec spec = model::pitch_grid(heatmap_field_geometry(in), columns, rows);
  lines_.clear();
  for (const auto& [level, is_threshold] : wanted) {
    ContourLine line{level, is_threshold, model::contour_segments(values, spec, level), {}};
    line.paths = join_contour_segments(line.segments);
    lines_.push_back(std::move(line));
  }
  last_inputs_ = in;
  last_levels_ = levels;
  last_threshold_ = threshold;
  return true;
}

}  // namespace fieldlens::render
