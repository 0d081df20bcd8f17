// Fresnel reflectance (core/render/materials/fresnel.h) against closed forms:
// normal incidence, Brewster's angle, total internal reflection, and the
// conductor formula written independently in real arithmetic.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/render/materials/fresnel.h"

namespace phosphor {
namespace {

double radians(double deg) { return deg * std::numbers::pi / 180.0; }

TEST(FresnelDielectric, NormalIncidence) {
  for (double n : {1.0, 1.33, 1.5, 2.4}) {
    double r = (n - 1) / (n + 1);
    EXPECT_NEAR(fresnelDielectric(1.0, n), r * r, 1e-15) << n;
    EXPECT_NEAR(fresnelDielectric(-1.0, n), r * r, 1e-15) << n;  // from inside, same
  }
}

TEST(FresnelDielectric, BrewsterAngleReflectsOnlyS) {
  const double n = 1.5, theta = std::atan(n);
  double rs = (n * n - 1) / (n * n + 1);  // r_s at Brewster's angle; r_p = 0
  EXPECT_NEAR(fresnelDielectric(std::cos(theta), n), 0.5 * rs * rs, 1e-14);
}

TEST(FresnelDielectric, TotalInternalReflectionAboveTheCriticalAngle) {
  const double n = 1.5, critical = std::asin(1.0 / n);  // 41.8°
  EXPECT_EQ(fresnelDielectric(-std::cos(critical + 1e-6), n), 1.0);
  EXPECT_EQ(fresnelDielectric(-std::cos(radians(60)), n), 1.0);
  EXPECT_LT(fresnelDielectric(-std::cos(critical - 1e-3), n), 1.0);
  EXPECT_LT(fresnelDielectric(std::cos(radians(60)), n), 1.0);  // never from outside
}

TEST(FresnelDielectric, IsTheSameForBothDirectionsOfARefractedPair) {
  const double n = 1.5;
  for (double deg : {0.0, 20.0, 45.0, 70.0, 89.0}) {
    double ci = std::cos(radians(deg));
    double ct = std::sqrt(1 - (1 - ci * ci) / (n * n));
    EXPECT_NEAR(fresnelDielectric(ci, n), fresnelDielectric(-ct, n), 1e-14) << deg;
  }
}

TEST(FresnelDielectric, GrazingIncidenceReflectsEverything) {
  EXPECT_NEAR(fresnelDielectric(0.0, 1.5), 1.0, 1e-15);
  EXPECT_NEAR(fresnelDielectric(1e-9, 1.5), 1.0, 1e-8);
}

TEST(FresnelConductor, NormalIncidence) {
  const double eta = 0.2, k = 3.0;
  double expected = ((eta - 1) * (eta - 1) + k * k) / ((eta + 1) * (eta + 1) + k * k);
  EXPECT_NEAR(fresnelConductor(1.0, eta, k), expected, 1e-14);
}

TEST(FresnelConductor, MatchesTheRealArithmeticFormAtEveryAngle) {
  // R_s and R_p via a² + b² = |n² − sin²θ| and a = Re √(n² − sin²θ)
  // (e.g. Born & Wolf §14.2), an independent route to the same result.
  auto reference = [](double c, double eta, double k) {
    double s2 = 1 - c * c, t = eta * eta - k * k - s2;
    double a2b2 = std::sqrt(t * t + 4 * eta * eta * k * k), a = std::sqrt(0.5 * (a2b2 + t));
    double rs = (a2b2 - 2 * a * c + c * c) / (a2b2 + 2 * a * c + c * c);
    double rp = rs * (a2b2 * c * c - 2 * a * c * s2 + s2 * s2) /
                (a2b2 * c * c + 2 * a * c * s2 + s2 * s2);
    return 0.5 * (rs + rp);
  };
  for (double eta : {0.2, 1.1, 2.9})
    for (double k : {0.5, 3.0, 7.0})
      for (double deg : {0.0, 30.0, 60.0, 80.0, 89.5})
        EXPECT_NEAR(fresnelConductor(std::cos(radians(deg)), eta, k),
                    reference(std::cos(radians(deg)), eta, k), 1e-12)
            << eta << " " << k << " " << deg;
}

TEST(FresnelConductor, WithoutAbsorptionIsTheDielectric) {
  for (double deg : {0.0, 30.0, 56.3, 80.0})
    EXPECT_NEAR(fresnelConductor(std::cos(radians(deg)), 1.5, 0.0),
                fresnelDielectric(std::cos(radians(deg)), 1.5), 1e-14)
        << deg;
}

TEST(FresnelConductor, GrazingAndBelowReflectEverything) {
  EXPECT_EQ(fresnelConductor(0.0, 0.2, 3.0), 1.0);
  EXPECT_EQ(fresnelConductor(-0.5, 0.2, 3.0), 1.0);
  EXPECT_NEAR(fresnelConductor(1e-9, 0.2, 3.0), 1.0, 1e-7);
}

}  // namespace
}  // namespace phosphor
