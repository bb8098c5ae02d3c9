#pragma once
// The visual angle alpha of the goal posts seen from a point (the paper's formula (2)).
#include "model/field_geometry.h"
#include "model/vec2.h"

namespace model {

// Formula (2) in the stable form atan2(|a x b|, a . b), a and b the vectors to the posts.
// Range [0, pi]; 0 exactly at a post.
double visual_angle(const Vec2& point, const GoalPosts& posts);

// Formula (2) literally: arccos of the normalised dot product. Unstable near 0 and pi;
// kept as the paper's reference for tests.
double visual_angle_arccos(const Vec2& point, const GoalPosts& posts);

// d of Model 1: the distance along x only from `x` to the goal line, in units of d_unit.
double goal_line_distance(double x, double goal_x, double d_unit);

}  // namespace model
