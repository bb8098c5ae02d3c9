#include "model/shooting_grid.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/evaluation.h"
#include "model/interference.h"
#include "model/kick_ability.h"
#include "model/shot_evaluation.h"
#include "model/visual_angle.h"

namespace model {

GridSpec pitch_grid(const FieldGeometry& field, int columns, int rows) {
  GridSpec spec;
  spec.columns = columns;
  spec.rows = rows;
  spec.x_min = -field.pitch_length / 2;
  spec.x_max = field.pitch_length / 2;
  spec.y_min = -field.pitch_width / 2;
  spec.y_max = field.pitch_width / 2;
  return spec;
}

ShooterContext shooter_context(const WorldState& world, Side attacking,
                               std::optional<int> shooter_unum, const PlayerTypes& types,
                               const ModelParams& params) {
  ShooterContext ctx;
  ctx.attacking = attacking;
  ctx.params = params;
  const bool known = shooter_unum && *shooter_unum >= 1 && *shooter_unum <= kMaxPlayersPerSide;
  ctx.kick = kick_ability(known ? world.player(attacking, *shooter_unum).type_id : -1, types,
                          params);
  ctx.opponents = on_pitch_positions(world, opponent(attacking));
  return ctx;
}

namespace {
GridSpec at_least_one_cell(GridSpec spec) {
  spec.columns = std::max(spec.columns, 1);
  spec.rows = std::max(spec.rows, 1);
  return spec;
}
}  // namespace

ShootingGrid::ShootingGrid(const GridSpec& requested)
    : spec_(at_least_one_cell(requested)),
      cell_y_(spec_.rows),
      cell_y2_(spec_.rows),
      shooting_(Eigen::ArrayXXf::Zero(spec_.rows, spec_.columns)),
      xi_(Eigen::ArrayXXi::Zero(spec_.rows, spec_.columns)),
      defensive_(Eigen::ArrayXXf::Zero(spec_.rows, spec_.columns)) {
  for (int r = 0; r < spec_.rows; ++r) {
    cell_y_[r] = spec_.cell_y(r);
    cell_y2_[r] = static_cast<float>(cell_y_[r] * cell_y_[r]);
  }
}

namespace {

// Rows whose centre lies strictly inside the open interval (lo, hi) of y.
void rows_between(const GridSpec& spec, double lo, double hi, int& begin, int& end) {
  const double step = (spec.y_max - spec.y_min) / spec.rows;
  const double y0 = spec.y_min + 0.5 * step;
  const auto clamp_row = [&](double r) {
    if (!(r > 0)) return 0.0;  // also NaN
    return std::min(r, static_cast<double>(spec.rows));
  };
  begin = static_cast<int>(clamp_row(std::floor((lo - y0) / step) + 1));
  end = static_cast<int>(clamp_row(std::ceil((hi - y0) / step)));
  if (end < begin) end = begin;
}

// Moves [begin, end) so that its edges agree with the exact predicate (the closed-form
// interval can be off by a cell where rounding decides).
template <class Inside>
void snap(int rows, Inside inside, int& begin, int& end) {
  while (begin > 0 && inside(begin - 1)) --begin;
  while (begin < end && !inside(begin)) ++begin;
  if (end < begin) end = begin;
  while (end < rows && inside(end)) ++end;
  while (end > begin && !inside(end - 1)) --end;
}

void add_one(int* xi, int begin, int end) {
  for (int r = begin; r < end; ++r) xi[r] += 1;
}

}  // namespace

void ShootingGrid::count_xi(const FieldGeometry& field, const ShooterContext& context) {
  xi_.setZero();
  const ModelParams& params = context.params;
  if (!params.xi_triangle_rule && !params.xi_press_rule) return;
  const GoalPosts posts = goal_posts(field, attacked_goal_x(field, context.attacking));
  const double r2 = params.press_radius * params.press_radius;
  const int rows = spec_.rows;

  for (int c = 0; c < spec_.columns; ++c) {
    const double x = spec_.cell_x(c);
    int* xi = xi_.col(c).data();
    for (const Vec2& o : context.opponents) {
      const auto cell = [&](int r) { return Vec2(x, cell_y_[r]); };
      int c0 = 0, c1 = 0;
      if (params.xi_triangle_rule) {
        // o is inside (P, A, B) iff P - o = s (o - A) + t (o - B) with s, t > 0: a cone with
        // apex o; on this column it is an interval of y from two linear inequalities.
        const Vec2 u = o - posts.first;
        const Vec2 v = o - posts.second;
        const double uv = u.x() * v.y() - u.y() * v.x();
        if (uv != 0) {
          const double sign = uv > 0 ? 1.0 : -1.0;
          const double qx = x - o.x();
          double lo = -INFINITY, hi = INFINITY;
          // sign (u.x (y - oy) - u.y qx) > 0 and sign (qx v.y - (y - oy) v.x) > 0
          const auto half_line = [&](double k, double c0_) {  // k (y - oy) + c0_ > 0
            if (k > 0) lo = std::max(lo, o.y() - c0_ / k);
            else if (k < 0) hi = std::min(hi, o.y() - c0_ / k);
            else if (!(c0_ > 0)) hi = -INFINITY;
          };
          half_line(sign * u.x(), -sign * u.y() * qx);
          half_line(-sign * v.x(), sign * qx * v.y());
          if (lo < hi) rows_between(spec_, lo, hi, c0, c1);
          else if (std::isfinite(lo)) rows_between(spec_, lo, lo, c0, c1);  // snap near it
          else if (std::isfinite(hi)) rows_between(spec_, hi, hi, c0, c1);
          snap(rows, [&](int r) { return inside_shot_triangle(cell(r), posts, o); }, c0, c1);
          add_one(xi, c0, c1);
        }
      }
      if (params.xi_press_rule) {
        const double qx = x - o.x();
        const double room = r2 - qx * qx;
        int p0 = 0, p1 = 0;
        if (room > 0) {
          const double half = std::sqrt(room);
          rows_between(spec_, o.y() - half, o.y() + half, p0, p1);
        } else {
          rows_between(spec_, o.y(), o.y(), p0, p1);
        }
        snap(rows, [&](int r) { return within_press_radius(cell(r), o, params.press_radius); },
             p0, p1);
        // Counted once: the part of the disk outside the triangle's interval.
        add_one(xi, p0, std::min(p1, c1 > c0 ? c0 : p1));
        if (c1 > c0) add_one(xi, std::max(p0, c1), p1);
      }
    }
  }
}

void ShootingGrid::evaluate_shooting(const FieldGeometry& field, const ShooterContext& context) {
  count_xi(field, context);
  const double goal_x = attacked_goal_x(field, context.attacking);
  const double h = field.goal_width / 2;
  const double f_ratio = context.kick.f_max > 0 ? context.kick.f / context.kick.f_max : 1.0;
  const int rows = spec_.rows;
  const float* __restrict y2 = cell_y2_.data();
  for (int c = 0; c < spec_.columns; ++c) {
    const double dx = goal_x - spec_.cell_x(c);
    const double one_d = 1 + std::abs(dx) / context.params.d_unit;
    // S = A + B - A B with A = alpha a, B = alpha b (formula (1)).
    const float a = static_cast<float>(1 / (std::numbers::pi * one_d * one_d));
    const float b = static_cast<float>(f_ratio / (one_d * std::numbers::pi));
    const float ab = a * b;
    // Posts at (goal_x, +-h): |a x b| = 2 h |dx| (x only), a . b = dx^2 - h^2 + y^2.
    const float cross = static_cast<float>(2 * h * std::abs(dx));
    const float dot_base = static_cast<float>(dx * dx - h * h);
    const int* __restrict xi = xi_.col(c).data();
    float* __restrict s = shooting_.col(c).data();
    for (int r = 0; r < rows; ++r) {
      const float alpha = atan2_upper(cross, dot_base + y2[r]);
      s[r] = alpha * (a + b - ab * alpha) / (1.0f + static_cast<float>(xi[r]));
    }
  }
}

void ShootingGrid::evaluate_defensive(const FieldGeometry& field, Side defending, double d_unit) {
  const double goal_x = own_goal_x(field, defending);
  const double h = field.goal_width / 2;
  const int rows = spec_.rows;
  const float* __restrict y2 = cell_y2_.data();
  for (int c = 0; c < spec_.columns; ++c) {
    const double dx = goal_x - spec_.cell_x(c);
    const double one_d = 1 + std::abs(dx) / d_unit;
    const float a = static_cast<float>(1 / (std::numbers::pi * one_d * one_d));  // formula (3)
    const float cross = static_cast<float>(2 * h * std::abs(dx));
    const float dot_base = static_cast<float>(dx * dx - h * h);
    float* __restrict out = defensive_.col(c).data();
    for (int r = 0; r < rows; ++r) out[r] = a * atan2_upper(cross, dot_base + y2[r]);
  }
}

ReferenceGrid shooting_grid_reference(const GridSpec& spec, const FieldGeometry& field,
                                      const ShooterContext& context) {
  ReferenceGrid out;
  shooting_grid_reference(spec, field, context, out);
  return out;
}

void shooting_grid_reference(const GridSpec& spec, const FieldGeometry& field,
                             const ShooterContext& context, ReferenceGrid& out) {
  out.shooting.resize(spec.rows, spec.columns);
  out.xi.resize(spec.rows, spec.columns);
  const double goal_x = attacked_goal_x(field, context.attacking);
  const GoalPosts posts = goal_posts(field, goal_x);
  for (int c = 0; c < spec.columns; ++c) {
    for (int r = 0; r < spec.rows; ++r) {
      const Vec2 p(spec.cell_x(c), spec.cell_y(r));
      const int xi = interference(p, posts, context.opponents, context.params).xi();
      out.xi(r, c) = xi;
      out.shooting(r, c) =
          shooting_success(goal_line_distance(p.x(), goal_x, context.params.d_unit),
                           visual_angle(p, posts), context.kick.f, context.kick.f_max, xi);
    }
  }
}

Eigen::ArrayXXd defensive_grid_reference(const GridSpec& spec, const FieldGeometry& field,
                                         Side defending, double d_unit) {
  Eigen::ArrayXXd out(spec.rows, spec.columns);
  const double goal_x = own_goal_x(field, defending);
  const GoalPosts posts = goal_posts(field, goal_x);
  for (int c = 0; c < spec.columns; ++c) {
    for (int r = 0; r < spec.rows; ++r) {
      const Vec2 p(spec.cell_x(c), spec.cell_y(r));
      out(r, c) = defensive(goal_line_distance(p.x(), goal_x, d_unit), visual_angle(p, posts));
    }
  }
  return out;
}

}  // namespace model
