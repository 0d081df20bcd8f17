// Chi-square tests of every BSDF sampling routine against its own pdf()
// (sphere_chi_square.h): wi binned over the sphere in 20 cos θ × 40 φ bins,
// expected counts from adaptive double-precision cubature of the hero lane's
// pdf() over each bin, failed samples tested as one more bin. Significance
// kChiSquareAlpha per test, fixed seeds. (GGX's visible-normal sampler on
// its own: ggx_visible_normal_test.cpp.)

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/render/materials/local_directions.h"
#include "support/material_fixtures.h"
#include "support/sphere_chi_square.h"

namespace phosphor {
namespace {

using test::kChiSquareAlpha;
using test::TestRng;

constexpr int kSamples = 1'000'000;

struct BsdfCase {
  std::string name;
  Material material;
  Vec3 wo;
  WavelengthSample lambda = test::defaultLanes();
};

std::vector<BsdfCase> bsdfCases() {
  Vec3 inside30 = test::direction(150, 20), inside55 = test::direction(125, 20);
  return {
      {"Diffuse", test::diffuse(0.8), test::direction(30, 0)},
      {"DiffuseTwoSidedBack", test::diffuse(0.8, true), test::direction(120, 70)},
      {"ConductorAlpha0p1", test::conductor(0.1f), test::direction(45, 30)},
      {"ConductorAlpha0p5", test::conductor(0.5f), test::direction(70, 0)},
      {"ConductorAlpha0p5Normal", test::conductor(0.5f), test::direction(0, 0)},
      {"DielectricAlpha0p2", test::dielectric(1.5, 0.2f), test::direction(40, 0)},
      {"DielectricAlpha0p5Grazing", test::dielectric(1.5, 0.5f), test::direction(75, 0)},
      {"DielectricAlpha0p2Inside", test::dielectric(1.5, 0.2f), inside30},
      {"DielectricAlpha0p5Inside", test::dielectric(1.5, 0.5f), inside30},
      {"DielectricAlpha0p5InsidePastCritical", test::dielectric(1.5, 0.5f), inside55},
      {"DispersiveBk7Alpha0p3", test::dielectric(test::bk7Sellmeier(), 0.3f), test::direction(50, 0),
       test::lanes(400, 517.5, 635, 752.5)},
  };
}

void PrintTo(const BsdfCase& c, std::ostream* os) { *os << c.name; }

class BsdfChiSquare : public ::testing::TestWithParam<BsdfCase> {};

TEST_P(BsdfChiSquare, SamplesFollowThePdf) {
  const BsdfCase& c = GetParam();
  auto sample = [&](TestRng& rng) -> std::optional<DVec3> {
    Vec2 u = test::uniform2(rng);
    auto s = c.material.sample({}, c.wo, u, rng.uniform(), c.lambda);
    if (!s) return std::nullopt;
    return toDouble(s->wi);
  };
  auto pdf = [&](const DVec3& wi) { return c.material.pdf({}, c.wo, toFloat(wi), c.lambda)[0]; };
  test::SphereChiSquareResult r = test::sphereChiSquare(sample, pdf, kSamples, 1234);
  EXPECT_GT(r.chiSquare.pValue, kChiSquareAlpha) << r.describe();
  EXPECT_LE(r.pdfIntegral, 1.0 + 1e-4) << r.describe();
}

INSTANTIATE_TEST_SUITE_P(Materials, BsdfChiSquare, ::testing::ValuesIn(bsdfCases()),
                         [](const auto& p) { return p.param.name; });

}  // namespace
}  // namespace phosphor
