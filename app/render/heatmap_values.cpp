#include "app/render/heatmap_values.h"

#include "model/xg_field.h"

namespace fieldlens::render {

HeatmapValues::HeatmapValues() = default;
HeatmapValues::~HeatmapValues() = default;

const Eigen::ArrayXXf& HeatmapValues::compute(const HeatmapInputs& in, int columns, int rows) {
  const model::FieldGeometry field = heatmap_field_geometry(in);
  const model::GridSpec spec = model::pitch_grid(field, columns, rows);
  if (in.xg) {
    model::xg_grid(in.xg_model, spec, field, xg_shooter_of(in), xg_);
    return xg_;
  }
  if (!grid_ || grid_->spec().columns != columns || grid_->spec().rows != rows ||
      grid_->spec().x_max != spec.x_max || grid_->spec().y_max != spec.y_max)
    grid_ = std::make_unique<model::ShootingGrid>(spec);
  if (in.defensive) {
    grid_->evaluate_defensive(field, in.shooter.side, in.d_unit);
    return grid_->defensive();
  }
  model::ShooterContext context;
  context.attacking = in.shooter.side;
  context.kick = model::KickAbility{in.f, in.f_max};
  context.opponents = in.opponents;
  context.params = xg_shooter_of(in).params;
  grid_->evaluate_shooting(field, context);
  return grid_->shooting();
}

}  // namespace fieldlens::render
