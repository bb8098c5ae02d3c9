#include "model/xg_field.h"

#include <algorithm>
#include <cmath>

#include "model/evaluation.h"
#include "model/interference.h"
#include "model/shots.h"
#include "model/visual_angle.h"

namespace model {

XgShooter xg_shooter(const WorldState& world, Side attacking, const ModelParams& params, double goalie_reach) {
  XgShooter s;
  s.attacking = attacking;
  s.params = params;
  s.goalie_reach = goalie_reach;
  for (const Player& p : world.side_players(opponent(attacking))) {
    if (!p.on_pitch()) continue;
    s.opponents.push_back(p.position);
    if (p.is_goalie() && !s.goalie) s.goalie = p.position;
  }
  return s;
}

ShotSample xg_sample_at(const Vec2& point, const FieldGeometry& field, const XgShooter& shooter) {
  const double goal_x = attacked_goal_x(field, shooter.attacking);
  const GoalPosts posts = goal_posts(field, goal_x);
  const Vec2 centre(goal_x, 0);
  ShotSample s;
  s.goal_line_m = std::abs(goal_x - point.x());
  s.alpha = visual_angle(point, posts);
  s.xi = interference(point, posts, shooter.opponents, shooter.params).xi();
  s.distance_m = (centre - point).norm();
  if (shooter.goalie) {
    s.goalie_line_m = distance_to_segment(*shooter.goalie, point, centre);
    s.goalie_shooter_m = (*shooter.goalie - point).norm();
    s.open_angle = open_angle(point, *shooter.goalie, shooter.goalie_reach, posts);
  } else {  // as ShotFinder::shot_of: no goalie is one far off, the whole mouth open
    s.goalie_line_m = s.goalie_shooter_m = s.distance_m;
    s.open_angle = s.alpha;
  }
  s.s = shooting_success(s.goal_line_m / shooter.params.d_unit, s.alpha, s.f, s.f_max, s.xi);
  return s;
}

double xg_at(const XgModel& model, const Vec2& point, const FieldGeometry& field, const XgShooter& shooter) {
  return xg_probability(model, xg_sample_at(point, field, shooter));
}

void xg_grid(const XgModel& model, const GridSpec& spec, const FieldGeometry& field, const XgShooter& shooter,
             Eigen::ArrayXXf& out) {
  out.resize(spec.rows, spec.columns);
  // xg_probability's sum, written out: features_of allocates a vector per call.
  double c[6] = {};
  for (std::size_t i = 0; i < model.coefficients.size() && i < 6; ++i) c[i] = model.coefficients[i];
  for (int column = 0; column < spec.columns; ++column)
    for (int row = 0; row < spec.rows; ++row) {
      const ShotSample s = xg_sample_at(Vec2(spec.cell_x(column), spec.cell_y(row)), field, shooter);
      const double z = model.intercept + c[0] * s.goal_line_m + c[1] * s.alpha + c[2] * s.xi +
                       c[3] * std::min(s.goalie_line_m, kXgFarGoalie) +
                       c[4] * std::min(s.goalie_shooter_m, kXgFarGoalie) + c[5] * s.open_angle;
      out(row, column) = static_cast<float>(1 / (1 + std::exp(-z)));
    }
}

}  // namespace model
