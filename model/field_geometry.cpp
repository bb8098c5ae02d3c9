#include "model/field_geometry.h"

namespace model {

FieldGeometry field_geometry_from(const ParamSet& p) {
  FieldGeometry g;
  // Pitch length/width are fixed in rcssserver 19 (not in server_param); goal_width is.
  g.pitch_length = p.get("pitch_length", g.pitch_length);
  g.pitch_width = p.get("pitch_width", g.pitch_width);
  g.goal_width = p.get("goal_width", g.goal_width);
  g.ball_size = p.get("ball_size", g.ball_size);
  return g;
}

double attacked_goal_x(const FieldGeometry& field, Side attacking) {
  return attacking == Side::Left ? field.pitch_length / 2 : -field.pitch_length / 2;
}

double own_goal_x(const FieldGeometry& field, Side side) {
  return attacked_goal_x(field, opponent(side));
}

GoalPosts goal_posts(const FieldGeometry& field, double goal_x) {
  return {Vec2(goal_x, -field.goal_width / 2), Vec2(goal_x, field.goal_width / 2)};
}

}  // namespace model
