// The concentric disk map's trigonometry (core/render/shared/sampling.h):
// a short series on one octant in place of libm. Checked against libm's
// double sin and cos, and the map against Shirley and Chiu's angle formula
// evaluated with them.

#include <gtest/gtest.h>

#include <cmath>

#include "core/render/shared/sampling.h"

namespace phosphor {
namespace {

TEST(DiskWarp, OctantSeriesMatchesLibm) {
  double worst = 0.0;
  for (int k = -100000; k <= 100000; ++k) {
    const double t = 0.25 * kPiD * k / 100000.0;
    double s, c;
    sinCosOfOctant(t, s, c);
    worst = std::max({worst, std::abs(s - std::sin(t)), std::abs(c - std::cos(t))});
  }
  // The series' first omitted term at π/4 is 7e-12; a float direction
  // resolves 6e-8.
  EXPECT_LT(worst, 1e-11);
}

TEST(DiskWarp, ConcentricMapMatchesItsAngleFormula) {
  double worst = 0.0;
  const int n = 701;  // odd: the grid passes through the centre and the diagonals
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u1 = i / double(n - 1) * (1.0 - 0x1p-40), u2 = j / double(n - 1) * (1.0 - 0x1p-40);
      const double a = 2.0 * u1 - 1.0, b = 2.0 * u2 - 1.0;
      double r = 0.0, phi = 0.0;
      if (a != 0.0 || b != 0.0) {
        if (std::abs(a) > std::abs(b)) r = a, phi = 0.25 * kPiD * (b / a);
        else r = b, phi = 0.5 * kPiD - 0.25 * kPiD * (a / b);
      }
      double x, y, radius;
      sampleConcentricDisk(u1, u2, x, y, radius);
      worst = std::max({worst, std::abs(x - r * std::cos(phi)), std::abs(y - r * std::sin(phi)),
                        std::abs(radius - std::hypot(x, y))});
      ASSERT_LE(x * x + y * y, 1.0 + 1e-12) << u1 << ", " << u2;
    }
  EXPECT_LT(worst, 1e-11);
}

}  // namespace
}  // namespace phosphor
