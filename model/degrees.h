#pragma once
// Angles in degrees, as the server and the logs give them.
#include <cmath>

namespace model {

// The same direction in (-180, 180].
inline double wrap_degrees(double deg) {
  deg = std::fmod(deg, 360.0);
  if (deg > 180) deg -= 360;
  if (deg <= -180) deg += 360;
  return deg;
}

}  // namespace model
