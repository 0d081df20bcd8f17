// Reciprocity of every non-delta BSDF. eval() returns f·|cos θ_i|, so
//   reflection:    eval(wo, wi)/|cos θ_i| = eval(wi, wo)/|cos θ_o|;
//   transmission (radiance convention, dielectric.h):
//                  eval(wo, wi)/(|cos θ_i| n_wo²) = eval(wi, wo)/(|cos θ_o| n_wi²),
// checked per lane with that lane's n(λ_j), to 1e-6 relative: the test
// divides by the float cosines, and float directions are unit only to ~1e-7.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/material_fixtures.h"

namespace phosphor {
namespace {

using test::TestRng;

bool near(double a, double b, double rel) {
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b));
}

// Random pairs on the requested sides; `nWo`, `nWi` give the IOR per lane on
// each side (1 for reflection).
template <class Sides, class Ratio>
void checkPairs(const Material& m, const std::string& name, Sides pick, Ratio ratio) {
  const WavelengthSample lambda = test::defaultLanes();
  TestRng rng(5);
  int nonzero = 0;
  for (int i = 0; i < 3000; ++i) {
    Vec3 wo = test::uniformDirection(rng), wi = test::uniformDirection(rng);
    if (!pick(wo, wi)) continue;
    LaneSpectrum a = m.eval({}, wo, wi, lambda), b = m.eval({}, wi, wo, lambda);
    for (int j = 0; j < kLanes; ++j) {
      double lhs = a[j] / std::abs(wi.z), rhs = b[j] / std::abs(wo.z);
      double r = ratio(lambda.lambda[j], wo, wi);  // (n_wo / n_wi)²
      ASSERT_TRUE(near(lhs, r * rhs, 1e-6)) << name << " lane " << j << ": " << lhs << " vs " << r * rhs;
      if (lhs > 0) ++nonzero;
    }
  }
  EXPECT_GT(nonzero, 1000) << name;
}

auto sameSideUp = [](Vec3 wo, Vec3 wi) { return wo.z > 0 && wi.z > 0; };
auto sameSide = [](Vec3 wo, Vec3 wi) { return wo.z * wi.z > 0; };
auto oppositeSides = [](Vec3 wo, Vec3 wi) { return wo.z * wi.z < 0; };
auto one = [](double, Vec3, Vec3) { return 1.0; };

TEST(BsdfReciprocity, Diffuse) { checkPairs(test::diffuse(0.6), "diffuse", sameSideUp, one); }

TEST(BsdfReciprocity, RoughConductor) {
  checkPairs(test::conductor(0.1f), "conductor 0.1", sameSideUp, one);
  checkPairs(test::conductor(0.5f), "conductor 0.5", sameSideUp, one);
  checkPairs(test::conductor(0.5f, true), "conductor 0.5 two-sided", sameSide, one);
}

TEST(BsdfReciprocity, RoughDielectricReflectionOnBothSides) {
  checkPairs(test::dielectric(1.5, 0.2f), "dielectric 0.2", sameSide, one);
  checkPairs(test::dielectric(test::bk7Sellmeier(), 0.5f), "BK7 0.5", sameSide, one);
}

TEST(BsdfReciprocity, RoughDielectricTransmissionScalesByTheIorSquared) {
  for (float alpha : {0.2f, 0.5f}) {
    Ior ior(test::bk7Sellmeier());
    // n_wo²/n_wi²: outside is air (1), inside is glass n(λ).
    auto ratio = [&](double l, Vec3 wo, Vec3) {
      double n = ior.eval(l);
      return wo.z > 0 ? 1.0 / (n * n) : n * n;
    };
    checkPairs(test::dielectric(test::bk7Sellmeier(), alpha), "BK7 transmission", oppositeSides, ratio);
  }
}

}  // namespace
}  // namespace phosphor
