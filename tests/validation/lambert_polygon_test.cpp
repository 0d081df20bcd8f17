// The reference itself (validation/lambert_polygon.h) against textbook
// configuration factors and a direct quadrature, so that the validation
// tests compare Phosphor with something known to be right.

#include <gtest/gtest.h>

#include <cmath>

#include "validation/gauss_legendre.h"
#include "validation/lambert_polygon.h"

namespace phosphor::validation {
namespace {

constexpr double kPiD = 3.14159265358979323846;

// The rectangle [x0, x1] × [z0, z1] in the plane y = c, wound either way.
Polygon wall(double x0, double x1, double z0, double z1, double c) {
  return {{x0, c, z0}, {x1, c, z0}, {x1, c, z1}, {x0, c, z1}};
}

TEST(LambertPolygon, ParallelRectangleOnTheNormalThroughACorner) {
  for (auto [a, b, c] : {std::array{1.0, 1.0, 1.0}, {0.7, 1.3, 0.9}, {5.0, 0.2, 0.01}, {0.01, 0.02, 3.0}}) {
    // The rectangle in the plane z = c above a receiver at the origin facing +z.
    Polygon p = {{0, 0, c}, {a, 0, c}, {a, b, c}, {0, b, c}};
    double expected = kPiD * parallelRectangleCornerFactor(a, b, c);
    EXPECT_NEAR(polygonIrradiance(p, DVec3(0), DVec3(0, 0, 1), 1.0), expected, 1e-13 * std::max(1.0, expected))
        << a << " " << b << " " << c;
    // Either winding, and any radiance.
    Polygon q(p.rbegin(), p.rend());
    EXPECT_NEAR(polygonIrradiance(q, DVec3(0), DVec3(0, 0, 1), 3.0), 3 * expected, 1e-12);
  }
  // The unit square at unit height: F = 0.13868 (Howell's table).
  EXPECT_NEAR(parallelRectangleCornerFactor(1, 1, 1), 0.1386, 1e-4);
}

TEST(LambertPolygon, PerpendicularRectangleAndClippingAtTheReceiverPlane) {
  const double a = 0.8, b = 1.1, c = 0.6;
  const double expected = kPiD * perpendicularRectangleCornerFactor(a, b, c);
  // Above the receiver's plane only: the catalogue's case.
  EXPECT_NEAR(polygonIrradiance(wall(0, a, 0, b, c), DVec3(0), DVec3(0, 0, 1), 1.0), expected, 1e-13);
  // The same wall extended below the plane by any amount: clipping keeps the same part.
  for (double below : {0.01, 0.5, 7.0})
    EXPECT_NEAR(polygonIrradiance(wall(0, a, -below, b, c), DVec3(0), DVec3(0, 0, 1), 1.0), expected, 1e-13);
  // Entirely below: nothing.
  EXPECT_EQ(polygonIrradiance(wall(0, a, -2, -1, c), DVec3(0), DVec3(0, 0, 1), 1.0), 0.0);
  // A direct quadrature of L cos θ_r cos θ_e / d² over the wall (smooth on it).
  const GaussLegendre rule(64);
  const std::vector<double> &x = rule.x, &w = rule.w;
  double quadrature = 0.0;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      DVec3 q(a * x[i], c, b * x[j]);
      double d2 = glm::dot(q, q);
      quadrature += a * b * w[i] * w[j] * (q.z / std::sqrt(d2)) * (c / std::sqrt(d2)) / d2;
    }
  EXPECT_NEAR(quadrature, expected, 1e-12);
  // The limit of a wall infinite in x and z: half the hemisphere, E = π/2.
  EXPECT_NEAR(polygonIrradiance(wall(-1e7, 1e7, -1, 1e7, c), DVec3(0), DVec3(0, 0, 1), 1.0), kPiD / 2, 1e-6);
}

TEST(LambertPolygon, DiskOnItsAxisAndItsTessellation) {
  const double r = 0.25, h = 0.6;
  auto ngon = [&](int n) {
    Polygon p;
    for (int i = 0; i < n; ++i) p.push_back({r * std::cos(2 * kPiD * i / n), r * std::sin(2 * kPiD * i / n), h});
    return p;
  };
  const double disk = diskOnAxisIrradiance(r, h, 1.0);
  // A fine polygon converges to the disk (the error falls as 1/n²: 1.4e-8 here).
  EXPECT_NEAR(polygonIrradiance(ngon(20000), DVec3(0), DVec3(0, 0, 1), 1.0), disk, 1e-7 * disk);
  // An inscribed 96-gon sends a little less; on the axis the deficit lies
  // between 0 and its area deficit 1 − sin(2π/n)/(2π/n).
  double e96 = polygonIrradiance(ngon(96), DVec3(0), DVec3(0, 0, 1), 1.0);
  double areaDeficit = 1.0 - std::sin(2 * kPiD / 96) / (2 * kPiD / 96);
  EXPECT_LT(e96, disk);
  EXPECT_GT(e96, disk * (1.0 - areaDeficit));
  // A disk filling the hemisphere: E = π L.
  EXPECT_NEAR(diskOnAxisIrradiance(1e6, 1e-3, 2.0), 2 * kPiD, 1e-9);
}

TEST(LambertPolygon, OneSidedEmitterIsDarkBehind) {
  Polygon p = {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  EXPECT_GT(oneSidedPolygonIrradiance(p, DVec3(0, 0, -1), DVec3(0), DVec3(0, 0, 1), 1.0), 0.0);
  EXPECT_EQ(oneSidedPolygonIrradiance(p, DVec3(0, 0, 1), DVec3(0), DVec3(0, 0, 1), 1.0), 0.0);
}

}  // namespace
}  // namespace phosphor::validation
