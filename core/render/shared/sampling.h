#pragma once
// Warps from the unit square to directions, with their solid-angle pdfs.
// Pure inline functions in double; u components in [0, 1).

#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace phosphor {

inline constexpr double kPiD = 3.14159265358979323846;
inline constexpr double kInvPiD = 0.31830988618379067154;

// sin θ and cos θ for θ in [−π/4, π/4], by their Taylor series to degree 11
// and 12: the first omitted terms are below 7e-12 and 4e-13 there, far
// under the float a direction is stored in. A call of libm's sincos cost
// about 3 % of a Cornell sample (callgrind).
inline void sinCosOfOctant(double t, double& s, double& c) {
  const double t2 = t * t;
  s = t * (1.0 + t2 * (-1.0 / 6.0 + t2 * (1.0 / 120.0 + t2 * (-1.0 / 5040.0 + t2 * (1.0 / 362880.0 +
                                                                                         t2 * (-1.0 / 39916800.0))))));
  c = 1.0 + t2 * (-0.5 + t2 * (1.0 / 24.0 + t2 * (-1.0 / 720.0 + t2 * (1.0 / 40320.0 +
                                                                       t2 * (-1.0 / 3628800.0 + t2 / 479001600.0)))));
}

// Shirley & Chiu's concentric map of the square onto the unit disk
// ("A Low Distortion Map Between Disk and Square", JGT 2(3), 1997). Its
// angle is π/4 · b/a in the octants around the x axis and π/2 − π/4 · a/b
// around the y axis, whose cosine and sine are the sine and cosine of
// π/4 · a/b: only angles in [−π/4, π/4] are needed. `radius` is the
// point's distance from the centre, max(|a|, |b|), known before the angle.
inline void sampleConcentricDisk(double u1, double u2, double& x, double& y, double& radius) {
  double a = 2.0 * u1 - 1.0, b = 2.0 * u2 - 1.0;
  if (a == 0.0 && b == 0.0) {
    x = y = radius = 0.0;
    return;
  }
  double s, c;
  if (std::abs(a) > std::abs(b)) {
    sinCosOfOctant(0.25 * kPiD * (b / a), s, c);
    x = a * c;
    y = a * s;
    radius = std::abs(a);
  } else {
    sinCosOfOctant(0.25 * kPiD * (a / b), s, c);
    x = b * s;
    y = b * c;
    radius = std::abs(b);
  }
}

// Cosine-weighted direction on the z > 0 hemisphere (Malley's method: the
// disk sample lifted to the hemisphere); pdf cos θ / π. z comes from the
// disk radius rather than from x and y, so its square root does not wait
// for the angle's series.
inline DVec3 sampleCosineHemisphere(double u1, double u2) {
  double x, y, r;
  sampleConcentricDisk(u1, u2, x, y, r);
  double z = std::sqrt(std::max(0.0, 1.0 - r * r));
  return {x, y, z};
}
inline double cosineHemispherePdf(double cosTheta) {
  return cosTheta > 0.0 ? cosTheta * kInvPiD : 0.0;
}

}  // namespace phosphor
