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

namespace {

// The open angle of open_angle() from the vectors to the posts (a, b) and to the goalie (g):
// every angle taken relative to the first post's direction straight from cross and dot
// products, one atan2 for the goalie instead of three atan2 and two remainders.
double open_angle_from(const Vec2& a, double cross, double alpha, const Vec2& g, double goalie_distance, double reach) {
  if (alpha <= 0 || goalie_distance <= reach) return 0;
  double lo = 0, hi = cross >= 0 ? alpha : -alpha;  // post2's direction relative to post1's
  if (hi < lo) std::swap(lo, hi);
  const double angle = std::atan2(a.x() * g.y() - a.y() * g.x(), a.dot(g));
  const double half = std::asin(std::min(1.0, reach / goalie_distance));
  const double covered = std::max(0.0, std::min(hi, angle + half) - std::max(lo, angle - half));
  return std::max(0.0, alpha - covered);
}

}  // namespace

void xg_grid(const XgModel& model, const GridSpec& spec, const FieldGeometry& field, const XgShooter& shooter,
             Eigen::ArrayXXf& out) {
  out.resize(spec.rows, spec.columns);
  const double goal_x = attacked_goal_x(field, shooter.attacking);
  const GoalPosts posts = goal_posts(field, goal_x);
  const Vec2 centre(goal_x, 0);
  // xg_sample_at and xg_probability written out (~2.5x faster: ~240 ns a cell before); the
  // tests hold it to them.
  for (int column = 0; column < spec.columns; ++column) {
    const double x = spec.cell_x(column);
    const double d = std::abs(goal_x - x);
    for (int row = 0; row < spec.rows; ++row) {
      const Vec2 p(x, spec.cell_y(row));
      const Vec2 a = posts.first - p, b = posts.second - p;
      const double cross = a.x() * b.y() - a.y() * b.x(), dot = a.dot(b);
      const double alpha = cross == 0 && dot == 0 ? 0 : std::atan2(std::abs(cross), dot);  // visual_angle
      const int xi = interference(p, posts, shooter.opponents, shooter.params).xi();
      double line = 0, to_shooter = 0, open = alpha;
      if (shooter.goalie) {
        const Vec2 g = *shooter.goalie - p;
        to_shooter = g.norm();
        line = distance_to_segment(*shooter.goalie, p, centre);
        open = open_angle_from(a, cross, alpha, g, to_shooter, shooter.goalie_reach);
      } else {
        line = to_shooter = (centre - p).norm();
      }
      const double features[6] = {d, alpha, static_cast<double>(xi), std::min(line, kXgFarGoalie),
                                  std::min(to_shooter, kXgFarGoalie), open};
      const double z = xg_logit(model, features, 6);
      out(row, column) = static_cast<float>(1 / (1 + std::exp(-z)));
    }
  }
}

}  // namespace model
