// The sphere chi-square harness itself (support/sphere_chi_square.h): its
// cubature against closed forms, a correct sampler passing, a slightly wrong
// one failing, and sampler failures counted as their own bin.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "support/sphere_chi_square.h"

namespace phosphor::test {
namespace {

constexpr double kPi = std::numbers::pi;

std::optional<DVec3> cosineDirection(TestRng& rng, double power) {
  // pdf (p + 1) cos^p θ / 2π on the upper hemisphere: cos θ = u^(1/(p+1)).
  double z = std::pow(rng.uniform(), 1.0 / (power + 1.0)), phi = 2.0 * kPi * rng.uniform();
  double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return DVec3(r * std::cos(phi), r * std::sin(phi), z);
}
double cosinePdf(const DVec3& w, double power) {
  return w.z > 0.0 ? (power + 1.0) * std::pow(w.z, power) / (2.0 * kPi) : 0.0;
}

TEST(SphereChiSquareHarness, CubatureMatchesClosedForms) {
  // ∫ over the upper hemisphere of cos θ / π is 1; over a polar cap z > 0.5
  // of a constant 1 it is the cap's solid angle 2π · 0.5.
  EXPECT_NEAR(integrateSphereRectangle([](const DVec3& w) { return std::max(0.0, w.z) / kPi; }, 0, 1,
                                       0, 2 * kPi, 1e-12),
              1.0, 1e-12);
  EXPECT_NEAR(integrateSphereRectangle([](const DVec3&) { return 1.0; }, 0.5, 1, 0, 2 * kPi, 1e-12),
              kPi, 1e-12);
  // A sharp lobe, (p + 1) cos^p θ / 2π with p = 200, over one bin of the
  // default 20 × 40 grid at the pole: (1 − 0.9^(p+1)) / 40.
  EXPECT_NEAR(integrateSphereRectangle([](const DVec3& w) { return cosinePdf(w, 200); }, 0.9, 1, 0,
                                       2 * kPi / 40, 1e-12),
              (1 - std::pow(0.9, 201)) / 40, 1e-11);
}

TEST(SphereChiSquareHarness, AcceptsACorrectSamplerAndRejectsAWrongOne) {
  auto good = sphereChiSquare([](TestRng& r) { return cosineDirection(r, 3.0); },
                              [](const DVec3& w) { return cosinePdf(w, 3.0); }, 200000, 5);
  EXPECT_GT(good.chiSquare.pValue, kChiSquareAlpha) << good.describe();
  EXPECT_NEAR(good.pdfIntegral, 1.0, 1e-9);
  // Sampling cos^3.1 against a claimed cos^3: a 3 % change in the exponent.
  auto bad = sphereChiSquare([](TestRng& r) { return cosineDirection(r, 3.1); },
                             [](const DVec3& w) { return cosinePdf(w, 3.0); }, 1000000, 5);
  EXPECT_LT(bad.chiSquare.pValue, kChiSquareAlpha) << bad.describe();
}

TEST(SphereChiSquareHarness, FailuresAreTheirOwnBin) {
  // Half the samples fail and the pdf says so (it integrates to 1/2).
  auto halfPdf = [](const DVec3& w) { return 0.5 * cosinePdf(w, 1.0); };
  auto honest = sphereChiSquare(
      [](TestRng& r) -> std::optional<DVec3> {
        if (r.uniform() < 0.5) return std::nullopt;
        return cosineDirection(r, 1.0);
      },
      halfPdf, 200000, 6);
  EXPECT_GT(honest.chiSquare.pValue, kChiSquareAlpha) << honest.describe();
  EXPECT_NEAR(honest.failures / honest.samples, 0.5, 0.01);
  // Failing a third of the time against the same pdf is caught.
  auto dishonest = sphereChiSquare(
      [](TestRng& r) -> std::optional<DVec3> {
        if (r.uniform() < 1.0 / 3.0) return std::nullopt;
        return cosineDirection(r, 1.0);
      },
      halfPdf, 200000, 6);
  EXPECT_LT(dishonest.chiSquare.pValue, kChiSquareAlpha) << dishonest.describe();
  // Samples in the lower hemisphere, where the pdf is zero, fail outright.
  auto impossible = sphereChiSquare(
      [](TestRng& r) -> std::optional<DVec3> {
        DVec3 w = *cosineDirection(r, 1.0);
        if (r.uniform() < 1e-4) w.z = -w.z;
        return w;
      },
      [](const DVec3& w) { return cosinePdf(w, 1.0); }, 200000, 7);
  EXPECT_GT(impossible.chiSquare.impossibleSamples, 0.0);
  EXPECT_EQ(impossible.chiSquare.pValue, 0.0);
}

}  // namespace
}  // namespace phosphor::test
