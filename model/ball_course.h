#pragma once
// Where a ball left alone goes: rcssserver moves it by its velocity each cycle and then
// multiplies the velocity by ball_decay, so it stops after |v| / (1 - decay) metres along a
// straight line. A recorded shot is a ball whose course ends inside a goal mouth.
#include <optional>

#include "model/ball.h"
#include "model/field_geometry.h"
#include "model/side.h"

namespace model {

inline constexpr double kDefaultBallDecay = 0.94;  // server::ball_decay

// How far the ball rolls before it stops (metres); decay outside (0, 1) counts as default.
double rolling_distance(const Ball& ball, double ball_decay = kDefaultBallDecay);

// The side whose attacked goal the ball's course enters (it crosses that goal line between
// the posts, widened by the ball's size, before it stops); none otherwise.
std::optional<Side> heading_into_goal(const Ball& ball, const FieldGeometry& field,
                                      double ball_decay = kDefaultBallDecay);

}  // namespace model
