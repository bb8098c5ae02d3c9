#pragma once
// The one point/vector type of the model: metres in rcssserver's field frame
// (x to the right, y down, origin at the centre spot).
#include <Eigen/Core>

namespace model {

using Vec2 = Eigen::Vector2d;

}  // namespace model
