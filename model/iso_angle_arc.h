#pragma once
// Iso-angle arcs (section 4, figure 6): every point of an arc through both posts sees the
// goal under the same visual angle (inscribed-angle theorem).
#include <vector>

#include "model/field_geometry.h"
#include "model/vec2.h"

namespace model {

struct IsoAngleArc {
  double alpha = 0;  // the visual angle seen from every point of the arc
  Vec2 center = Vec2::Zero();
  double radius = 0;
};

// The circle for alpha in (0, pi): centre on the goal's axis, (w/2)/tan(alpha) in front of
// the goal line (behind it for alpha > pi/2), radius (w/2)/sin(alpha). Other alphas are
// clamped into (0, pi).
IsoAngleArc iso_angle_arc(const FieldGeometry& field, double goal_x, double alpha);

// The arc's part on the pitch side of the goal line and inside the pitch, as polylines
// (clipping by the touch lines can cut it in pieces); `segments` samples the full side.
std::vector<std::vector<Vec2>> iso_angle_arc_polylines(const IsoAngleArc& arc,
                                                       const FieldGeometry& field, double goal_x,
                                                       int segments = 64);

}  // namespace model
