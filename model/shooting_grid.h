#pragma once
// Shooting_Success (Model 1) and Defensive (Model 2) over the pitch on a grid, into
// preallocated Eigen arrays that are re-evaluated in place (no allocation per call).
// Arrays are rows x columns = (y, x), column-major: one column of cells (one x) is
// contiguous, because d depends on x only.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "model/field_geometry.h"
#include "model/float_math.h"
#include "model/model_params.h"
#include "model/side.h"
#include "model/vec2.h"
#include "model/world_state.h"
#include "model/player_type.h"

namespace model {

// Cell centres: x_c = x_min + (c + 0.5) (x_max - x_min) / columns, likewise y.
struct GridSpec {
  int columns = 1050;
  int rows = 680;
  double x_min = -52.5, x_max = 52.5;
  double y_min = -34.0, y_max = 34.0;

  double cell_x(int column) const { return x_min + (column + 0.5) * (x_max - x_min) / columns; }
  double cell_y(int row) const { return y_min + (row + 0.5) * (y_max - y_min) / rows; }
};

// The whole pitch at `columns` x `rows` cells.
GridSpec pitch_grid(const FieldGeometry& field, int columns, int rows);

// Who shoots: the attacking side, its f / f_max, and the opponents that give xi.
struct ShooterContext {
  Side attacking = Side::Left;
  KickAbility kick;
  std::vector<Vec2> opponents;
  ModelParams params;  // d_unit, the xi rules and press_radius
};

// The context of `shooter` in `world`: its side, its f / f_max (kick_ability) and the other
// side's on-pitch players. Without a shooter (std::nullopt unum), f = f_max.
ShooterContext shooter_context(const WorldState& world, Side attacking,
                               std::optional<int> shooter_unum, const PlayerTypes& types,
                               const ModelParams& params);

class ShootingGrid {
 public:
  // Allocates every buffer once (at least 1 x 1 cells).
  explicit ShootingGrid(const GridSpec& spec);

  const GridSpec& spec() const { return spec_; }

  // S per cell (float) and xi per cell, for the context's shooter.
  void evaluate_shooting(const FieldGeometry& field, const ShooterContext& context);
  // D per cell for the goal `defending` defends.
  void evaluate_defensive(const FieldGeometry& field, Side defending, double d_unit);

  const Eigen::ArrayXXf& shooting() const { return shooting_; }
  const Eigen::ArrayXXi& xi() const { return xi_; }
  const Eigen::ArrayXXf& defensive() const { return defensive_; }

 private:
  void count_xi(const FieldGeometry& field, const ShooterContext& context);

  GridSpec spec_;
  Eigen::ArrayXd cell_y_;   // per row
  Eigen::ArrayXf cell_y2_;  // y^2 per row
  Eigen::ArrayXXf shooting_;
  Eigen::ArrayXXi xi_;
  Eigen::ArrayXXf defensive_;
};

// The plain scalar loop over the same cells, in double, with the model's scalar functions:
// the benchmark's baseline and the tests' oracle.
struct ReferenceGrid {
  Eigen::ArrayXXd shooting;
  Eigen::ArrayXXi xi;
};
ReferenceGrid shooting_grid_reference(const GridSpec& spec, const FieldGeometry& field,
                                      const ShooterContext& context);
// The same into `out` (resized only when its shape differs), for a fair benchmark.
void shooting_grid_reference(const GridSpec& spec, const FieldGeometry& field,
                             const ShooterContext& context, ReferenceGrid& out);
Eigen::ArrayXXd defensive_grid_reference(const GridSpec& spec, const FieldGeometry& field,
                                         Side defending, double d_unit);

}  // namespace model
