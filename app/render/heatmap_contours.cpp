#include "app/render/heatmap_contours.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "model/shooting_grid.h"

namespace fieldlens::render {

double contour_cell(const HeatmapInputs& in) {
  return in.cell >= kHeatmapCellPlaying ? std::max(in.cell, kContourCellPlaying) : std::max(in.cell, kContourCellMin);
}

bool HeatmapContours::update(const HeatmapInputs& in, const std::vector<double>& levels, double threshold) {
  if (last_inputs_ && *last_inputs_ == in && last_levels_ == levels && last_threshold_ == threshold) return false;
  const double cell = contour_cell(in);
  model::FieldGeometry field;
  field.pitch_length = in.pitch_length;
  field.pitch_width = in.pitch_width;
  field.goal_width = std::abs(in.post2.y() - in.post1.y());
  const int columns = std::clamp(static_cast<int>(std::lround(in.pitch_length / cell)), 2, 2048);
  const int rows = std::clamp(static_cast<int>(std::lround(in.pitch_width / cell)), 2, 2048);
  model::ShootingGrid grid(model::pitch_grid(field, columns, rows));
  model::ModelParams params;
  params.d_unit = in.d_unit;
  params.press_radius = in.press_radius;
  params.xi_triangle_rule = in.count_triangle;
  params.xi_press_rule = in.count_press;
  std::vector<std::pair<double, bool>> wanted;
  for (const double level : levels) wanted.push_back({level, false});
  if (in.defensive) {
    grid.evaluate_defensive(field, in.shooter.side, in.d_unit);
  } else {
    model::ShooterContext context;
    context.attacking = in.shooter.side;
    context.kick = model::KickAbility{in.f, in.f_max};
    context.opponents = in.opponents;
    context.params = params;
    grid.evaluate_shooting(field, context);
    wanted.push_back({threshold, true});
  }
  const Eigen::ArrayXXf& values = in.defensive ? grid.defensive() : grid.shooting();
  lines_.clear();
  for (const auto& [level, is_threshold] : wanted) {
    ContourLine line{level, is_threshold, model::contour_segments(values, grid.spec(), level), {}};
    line.paths = join_contour_segments(line.segments);
    lines_.push_back(std::move(line));
  }
  last_inputs_ = in;
  last_levels_ = levels;
  last_threshold_ = threshold;
  return true;
}

}  // namespace fieldlens::render
