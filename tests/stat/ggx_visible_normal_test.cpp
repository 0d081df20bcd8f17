// Chi-square test of GGX visible-normal sampling (Heitz 2018) against the
// density D_wo(m) = G1(wo) max(0, wo·m) D(m) / wo.z (microfacet.h), with the
// shared sphere harness (sphere_chi_square.h): 20 cos θ × 40 φ bins,
// adaptive cubature of D_wo, significance kChiSquareAlpha, fixed seeds.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <ostream>
#include <string>

#include "core/render/materials/microfacet.h"
#include "support/sphere_chi_square.h"

namespace phosphor {
namespace {

using test::kChiSquareAlpha;
using test::TestRng;

constexpr int kSamples = 1'000'000;

DVec3 polarDegrees(double theta, double phi) {
  theta *= std::numbers::pi / 180.0;
  phi *= std::numbers::pi / 180.0;
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

struct VndfCase {
  std::string name;
  double alpha, thetaDeg;
};

void PrintTo(const VndfCase& c, std::ostream* os) { *os << c.name; }

class GgxVisibleNormalChiSquare : public ::testing::TestWithParam<VndfCase> {};

TEST_P(GgxVisibleNormalChiSquare, SamplesFollowTheVisibleNormalDensity) {
  const VndfCase& c = GetParam();
  GgxDistribution ggx(c.alpha);
  DVec3 wo = polarDegrees(c.thetaDeg, 25);
  auto sample = [&](TestRng& rng) -> std::optional<DVec3> {
    return ggx.sampleVisible(wo, rng.uniform(), rng.uniform());
  };
  auto pdf = [&](const DVec3& m) { return ggx.pdfVisible(wo, m); };
  test::SphereChiSquareResult r = test::sphereChiSquare(sample, pdf, kSamples, 99);
  EXPECT_GT(r.chiSquare.pValue, kChiSquareAlpha) << r.describe();
  EXPECT_NEAR(r.pdfIntegral, 1.0, 1e-5) << r.describe();
  EXPECT_EQ(r.failures, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Ggx, GgxVisibleNormalChiSquare,
                         ::testing::Values(VndfCase{"Alpha0p1Theta60", 0.1, 60},
                                           VndfCase{"Alpha0p5Normal", 0.5, 0},
                                           VndfCase{"Alpha0p5Theta85", 0.5, 85},
                                           VndfCase{"Alpha1p0Theta40", 1.0, 40}),
                         [](const auto& p) { return p.param.name; });

}  // namespace
}  // namespace phosphor
