#pragma once
// Branch-free single-precision approximations that the compiler vectorises (the grids'
// inner loops call them per cell; <cmath>'s calls would not vectorise). Inline on purpose.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace model {

// atan2(y, x) for y >= 0, in [0, pi], max error ~2e-7 rad; 0 at (0, 0). Octant reduction to
// t in [0, 1], then Cephes' atanf (reduction at tan(pi/8)).
inline float atan2_upper(float y, float x) {
  const float ax = std::abs(x);
  const float hi = std::max(y, ax);
  const float lo = std::min(y, ax);
  const float t = hi > 0 ? lo / hi : 0.0f;
  const bool reduce = t > 0.414213562f;
  const float u = reduce ? (t - 1.0f) / (t + 1.0f) : t;
  const float z = u * u;
  float r = (((8.05374449538e-2f * z - 1.38776856032e-1f) * z + 1.99777106478e-1f) * z -
             3.33329491539e-1f) * z * u + u;
  r += reduce ? 0.785398163f : 0.0f;
  r = y > ax ? 1.57079633f - r : r;
  r = x < 0 ? 3.14159265f - r : r;
  return r;
}

// 2^x, relative error < 2e-6; x is clamped to [-126, 126] (so 2^-126 stands for 0), NaN taken
// as -126 (no float-to-int conversion of a NaN).
inline float exp2_approx(float x) {
  x = x >= -126.0f ? std::min(x, 126.0f) : -126.0f;
  // The whole part: x + 127 > 0 truncates down (a hair below an integer it may round up in the
  // addition, leaving f a hair below 0, which the polynomial takes as well).
  const int whole = static_cast<int>(x + 127.0f) - 127;
  const float f = x - static_cast<float>(whole);
  // e^(f ln 2), Taylor to the 7th power.
  const float p = 1.0f + f * (0.693147181f + f * (0.240226507f + f * (0.0555041087f + f * (0.00961812911f +
                  f * (0.00133335581f + f * (0.000154035304f + f * 0.0000152527339f))))));
  return std::bit_cast<float>(static_cast<std::int32_t>((whole + 127) << 23)) * p;
}

}  // namespace model
