#include "model/shot_evaluation.h"

#include "model/evaluation.h"
#include "model/visual_angle.h"

namespace model {

ShotEvaluation evaluate_shot(const Vec2& point, Side attacking, const KickAbility& kick,
                             std::span<const Vec2> opponents, const FieldGeometry& field,
                             const ModelParams& params) {
  ShotEvaluation e;
  e.point = point;
  e.goal_x = attacked_goal_x(field, attacking);
  const GoalPosts posts = goal_posts(field, e.goal_x);
  e.d = goal_line_distance(point.x(), e.goal_x, params.d_unit);
  e.alpha = visual_angle(point, posts);
  e.interference = interference(point, posts, opponents, params);
  e.kick = kick;
  e.s = shooting_success(e.d, e.alpha, kick.f, kick.f_max, e.interference.xi());
  return e;
}

std::vector<Vec2> on_pitch_positions(const WorldState& world, Side side) {
  std::vector<Vec2> positions;
  for (const Player& p : world.side_players(side))
    if (p.on_pitch()) positions.push_back(p.position);
  return positions;
}

}  // namespace model
