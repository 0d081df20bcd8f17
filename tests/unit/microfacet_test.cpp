// GGX (core/render/materials/microfacet.h): normalisation of D and of the visible
// normal density by adaptive cubature, Smith Λ closed forms, and the two
// height-correlated G2 forms.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/render/materials/microfacet.h"
#include "support/sphere_chi_square.h"

namespace phosphor {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

DVec3 polar(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// A direction whose Smith Λ equals `lambda` for the given α:
// Λ = (√(1 + α² tan²θ) − 1)/2  ⇔  tan θ = √((2Λ + 1)² − 1) / α.
DVec3 withLambda(double alpha, double lambda, double phi) {
  double tanTheta = std::sqrt((2 * lambda + 1) * (2 * lambda + 1) - 1) / alpha;
  return polar(std::atan(tanTheta), phi);
}

TEST(Ggx, RoughnessIsAlphaClampedBelow) {
  EXPECT_EQ(GgxDistribution(0.3).alpha(), 0.3);
  EXPECT_EQ(GgxDistribution(0.0).alpha(), GgxDistribution::kMinAlpha);
}

TEST(Ggx, ProjectedNormalDensityIntegratesToOne) {
  for (double alpha : {0.05, 0.2, 0.7, 1.5}) {
    GgxDistribution g(alpha);
    double integral = test::integrateSphereRectangle(
        [&](const DVec3& m) { return g.d(m) * m.z; }, 0.0, 1.0, 0.0, kTwoPi, 1e-10);
    EXPECT_NEAR(integral, 1.0, 1e-7) << alpha;
  }
}

TEST(Ggx, VisibleNormalDensityIntegratesToOne) {
  for (double alpha : {0.1, 0.5})
    for (double thetaO : {0.0, 0.7, 1.4}) {
      GgxDistribution g(alpha);
      DVec3 wo = polar(thetaO, 0.3);
      double integral = test::integrateSphereRectangle(
          [&](const DVec3& m) { return g.pdfVisible(wo, m); }, 0.0, 1.0, 0.0, kTwoPi, 1e-10);
      EXPECT_NEAR(integral, 1.0, 1e-6) << alpha << " " << thetaO;
    }
}

TEST(Ggx, SmithLambdaClosedForms) {
  GgxDistribution g(0.4);
  EXPECT_EQ(g.smithLambda({0, 0, 1}), 0.0);
  EXPECT_EQ(g.smithLambda({0, 0, -1}), 0.0);
  EXPECT_NEAR(g.smithLambda(withLambda(0.4, 1.0, 0.2)), 1.0, 1e-12);
  EXPECT_NEAR(g.g1(withLambda(0.4, 3.0, 1.0)), 0.25, 1e-12);
  EXPECT_TRUE(std::isinf(g.smithLambda({1, 0, 0})));
  EXPECT_EQ(g.g1({1, 0, 0}), 0.0);
}

TEST(Ggx, HeightCorrelatedReflectionAndTransmission) {
  const double alpha = 0.6;
  GgxDistribution g(alpha);
  DVec3 a = withLambda(alpha, 1.0, 0.0), b = withLambda(alpha, 1.0, 2.0);
  DVec3 below = {b.x, b.y, -b.z};
  EXPECT_NEAR(g.g2Reflection(a, b), 1.0 / 3.0, 1e-12);      // 1/(1 + 1 + 1)
  EXPECT_NEAR(g.g2Transmission(a, below), 1.0 / 6.0, 1e-11);  // B(2, 2)
  DVec3 c = withLambda(alpha, 2.5, 1.0);
  // B(2, 3.5) = Γ(2)Γ(3.5)/Γ(5.5) = 1/(3.5 · 4.5).
  EXPECT_NEAR(g.g2Transmission(a, {c.x, c.y, -c.z}), 1.0 / (3.5 * 4.5), 1e-11);
  EXPECT_NEAR(g.g2Transmission({0, 0, 1}, {0, 0, -1}), 1.0, 1e-12);
  // Symmetric, and bounded by the separable product the way the height
  // correlation says: above it for reflection, below it for transmission.
  for (double la : {0.01, 0.5, 4.0, 200.0})
    for (double lb : {0.0, 0.3, 7.0, 1000.0}) {
      DVec3 u = withLambda(alpha, la, 0.1), v = withLambda(alpha, lb, 2.0);
      DVec3 vBelow = {v.x, v.y, -v.z};
      double separable = g.g1(u) * g.g1(v);
      EXPECT_NEAR(g.g2Reflection(u, v), g.g2Reflection(v, u), 1e-15);
      EXPECT_NEAR(g.g2Transmission(u, vBelow), g.g2Transmission(vBelow, u), 1e-13);
      EXPECT_GE(g.g2Reflection(u, v), separable * (1 - 1e-12));
      EXPECT_LE(g.g2Transmission(u, vBelow), separable * (1 + 1e-9));
    }
}

TEST(Ggx, VisibleNormalsFaceTheViewer) {
  GgxDistribution g(0.5);
  DVec3 wo = polar(1.3, 0.4);
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      DVec3 m = g.sampleVisible(wo, (i + 0.5) / 64, (j + 0.5) / 64);
      EXPECT_NEAR(glm::length(m), 1.0, 1e-12);
      EXPECT_GE(m.z, 0.0);
      EXPECT_GE(glm::dot(wo, m), -1e-12);
    }
}

}  // namespace
}  // namespace phosphor
