#pragma once
// Warps from the unit square to directions, with their solid-angle pdfs.
// Pure inline functions in double; u components in [0, 1).

#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace phosphor {

inline constexpr double kPiD = 3.14159265358979323846;
inline constexpr double kInvPiD = 0.31830988618379067154;

// Shirley & Chiu's concentric map of the square onto the unit disk
// ("A Low Distortion Map Between Disk and Square", JGT 2(3), 1997).
inline void sampleConcentricDisk(double u1, double u2, double& x, double& y) {
  double a = 2.0 * u1 - 1.0, b = 2.0 * u2 - 1.0;
  if (a == 0.0 && b == 0.0) {
    x = y = 0.0;
    return;
  }
  double r, phi;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = 0.25 * kPiD * (b / a);
  } else {
    r = b;
    phi = 0.5 * kPiD - 0.25 * kPiD * (a / b);
  }
  x = r * std::cos(phi);
  y = r * std::sin(phi);
}

// Cosine-weighted direction on the z > 0 hemisphere (Malley's method: the
// disk sample lifted to the hemisphere); pdf cos θ / π.
inline DVec3 sampleCosineHemisphere(double u1, double u2) {
  double x, y;
  sampleConcentricDisk(u1, u2, x, y);
  double z = std::sqrt(std::max(0.0, 1.0 - x * x - y * y));
  return {x, y, z};
}
inline double cosineHemispherePdf(double cosTheta) {
  return cosTheta > 0.0 ? cosTheta * kInvPiD : 0.0;
}

}  // namespace phosphor
