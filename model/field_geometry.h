#pragma once
// Sizes of the pitch, from server_param (rcssserver's defaults when absent).
#include "model/server_params.h"
#include "model/side.h"
#include "model/vec2.h"

namespace model {

struct FieldGeometry {
  double pitch_length = 105.0;
  double pitch_width = 68.0;
  double pitch_margin = 5.0;
  double goal_width = 14.02;
  double goal_depth = 2.44;
  double penalty_area_length = 16.5;
  double penalty_area_width = 40.32;
  double goal_area_length = 5.5;
  double goal_area_width = 18.32;
  double center_circle_radius = 9.15;
  double corner_arc_radius = 1.0;
  double penalty_spot_distance = 11.0;
  double ball_size = 0.085;

  bool operator==(const FieldGeometry&) const = default;
};

// Reads goal_width, ball_size, ... from server_param; what is missing keeps its default.
FieldGeometry field_geometry_from(const ParamSet& server_params);

// The goal line `attacking` shoots at: left attacks x = +pitch_length/2.
double attacked_goal_x(const FieldGeometry& field, Side attacking);
// The goal line `side` defends.
double own_goal_x(const FieldGeometry& field, Side side);

struct GoalPosts {
  Vec2 first;   // y = -goal_width/2
  Vec2 second;  // y = +goal_width/2
};
GoalPosts goal_posts(const FieldGeometry& field, double goal_x);

}  // namespace model
