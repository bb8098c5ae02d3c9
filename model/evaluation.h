#pragma once
// The paper's evaluation functions: Shooting_Success (Model 1), Defensive (Model 2) with
// its gradient, and Believe (Model 3).
#include <Eigen/Core>

#include "model/field_geometry.h"
#include "model/vec2.h"

namespace model {

// Model 1, formula (1): [A + B (1 - A)] / (1 + xi), A = alpha / (pi (1+d)^2),
// B = f alpha / (f_max (1+d) pi). In [0, 1] for d >= 0, alpha in [0, pi], 0 <= f <= f_max.
// f_max <= 0 (a broken player_type) counts as f = f_max.
double shooting_success(double d, double alpha, double f, double f_max, int xi);

// Model 2, formula (3): alpha / (pi (1+d)^2), d and alpha to the side's own goal.
double defensive(double d, double alpha);

// Formula (4): the gradient of Defensive in (d, alpha) space, (dD/dd, dD/dalpha).
Eigen::Vector2d paper_gradient(double d, double alpha);

// The field-space gradient of Defensive at `point` for the goal at `goal_x` (chain rule of
// formula (4) with grad d and the closed-form grad alpha); per metre. Zero components where
// D is not differentiable (on the goal line or its extension).
Vec2 field_gradient(const Vec2& point, const FieldGeometry& field, double goal_x, double d_unit);

// Model 3, formula (5): 1 / d^2, d the distance between two players (infinite at 0).
double believe(double distance);
// The message is trusted when Believe >= the threshold (section 7).
bool trusted(double believe_value, double trust_threshold);

}  // namespace model
