// White-furnace tests: the directional albedo ∫ f |cos θ_i| dω_i of every
// BSDF, estimated two independent ways: the mean of f/pdf over sample()
// (failures count as 0), and the mean of 4π · eval() over uniformly drawn
// directions. z-tests (support/z_test.h) with kZTestSigmas = 4 standard
// errors: the two estimates agree, the albedo is ≤ 1, and equals R(λ)
// exactly for diffuse. Dielectric transmission is weighted by η_rel² to undo
// the radiance factor (dielectric.h), so R + T ≤ 1, and = 1 when smooth.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "support/material_fixtures.h"
#include "support/z_test.h"

namespace phosphor {
namespace {

using test::kZTestSigmas;
using test::MeanEstimate;
using test::TestRng;
using test::zScore;

constexpr int kSampled = 200'000;   // sample() draws
constexpr int kUniform = 1'000'000;  // uniform directions for eval()
constexpr double kFourPi = 4.0 * std::numbers::pi;

// Radiance factor to undo for lane j: η_rel(λ_j)² on transmission, else 1.
using Unscale = std::function<double(Vec3 wo, Vec3 wi, double lambda)>;
const Unscale kNoUnscale = [](Vec3, Vec3, double) { return 1.0; };

Unscale dielectricUnscale(IorDesc desc) {
  return [ior = Ior(desc)](Vec3 wo, Vec3 wi, double lambda) {
    if (wo.z * wi.z >= 0) return 1.0;
    double n = ior.eval(lambda), eta = wo.z > 0 ? n : 1 / n;
    return eta * eta;
  };
}

struct Albedo {
  std::array<MeanEstimate, kLanes> sampled, uniform;
};

// Lane j's sampled estimate is f_j / pdf_0: the direction was drawn by the hero.
Albedo estimate(const Material& m, Vec3 wo, const WavelengthSample& lambda, const Unscale& unscale,
                unsigned long long seed) {
  Albedo a;
  TestRng rng(seed);
  for (int i = 0; i < kSampled; ++i) {
    auto s = m.sample({}, wo, test::uniform2(rng), rng.uniform(), lambda);
    for (int j = 0; j < kLanes; ++j)
      a.sampled[j].add(s ? s->f[j] / s->pdf[0] * unscale(wo, s->wi, lambda.lambda[j]) : 0.0);
  }
  for (int i = 0; i < kUniform; ++i) {
    Vec3 wi = test::uniformDirection(rng);
    LaneSpectrum f = m.eval({}, wo, wi, lambda);
    for (int j = 0; j < kLanes; ++j) a.uniform[j].add(kFourPi * f[j] * unscale(wo, wi, lambda.lambda[j]));
  }
  return a;
}

TEST(BsdfFurnace, DiffuseAlbedoIsTheReflectance) {
  Material m(DiffuseMaterial(DiffuseDesc{test::rampSpectrum(0.2, 0.9), {}}), false);
  const WavelengthSample lambda = test::defaultLanes();
  for (double theta : {0.0, 45.0, 85.0}) {
    Albedo a = estimate(m, test::direction(theta, 10), lambda, kNoUnscale, 17);
    for (int j = 0; j < kLanes; ++j) {
      double r = test::rampSpectrum(0.2, 0.9).eval(lambda.lambda[j]);
      // f/pdf = R exactly for cosine sampling: zero variance, so the z-test
      // needs equality up to rounding.
      EXPECT_NEAR(a.sampled[j].mean(), r, 1e-12) << theta;
      EXPECT_LT(a.sampled[j].standardError(), 1e-12);
      EXPECT_LT(std::abs(zScore(a.uniform[j], r)), kZTestSigmas)
          << theta << ": " << a.uniform[j].mean() << " ± " << a.uniform[j].standardError() << " vs " << r;
    }
  }
}

struct FurnaceCase {
  std::string name;
  Material material;
  Vec3 wo;
  Unscale unscale;
  bool allLanes;  // lanes share the hero's support (not so for dispersion)
};

void PrintTo(const FurnaceCase& c, std::ostream* os) { *os << c.name; }

class BsdfFurnace : public ::testing::TestWithParam<FurnaceCase> {};

TEST_P(BsdfFurnace, AlbedoAtMostOneAndBothEstimatesAgree) {
  const FurnaceCase& c = GetParam();
  const WavelengthSample lambda = test::defaultLanes();
  Albedo a = estimate(c.material, c.wo, lambda, c.unscale, 23);
  for (int j = 0; j < (c.allLanes ? kLanes : 1); ++j) {
    const MeanEstimate &s = a.sampled[j], &u = a.uniform[j];
    std::string what = c.name + " lane " + std::to_string(j) + ": sampled " + std::to_string(s.mean()) +
                       " ± " + std::to_string(s.standardError()) + ", uniform " +
                       std::to_string(u.mean()) + " ± " + std::to_string(u.standardError());
    EXPECT_LT(zScore(s, 1.0), kZTestSigmas) << what;
    EXPECT_LT(zScore(u, 1.0), kZTestSigmas) << what;
    EXPECT_LT(std::abs(zScore(s, u)), kZTestSigmas) << what;
    EXPECT_GT(s.mean(), 0.5) << what;  // not vacuous: these keep most of the energy
  }
}

std::vector<FurnaceCase> furnaceCases() {
  auto glass = dielectricUnscale(1.5);
  auto bk7 = dielectricUnscale(test::bk7Sellmeier());
  return {
      {"ConductorAlpha0p1", test::brightConductor(0.1f), test::direction(45, 0), kNoUnscale, true},
      {"ConductorAlpha0p5", test::brightConductor(0.5f), test::direction(70, 0), kNoUnscale, true},
      {"DielectricAlpha0p2", test::dielectric(1.5, 0.2f), test::direction(40, 0), glass, true},
      {"DielectricAlpha0p5Grazing", test::dielectric(1.5, 0.5f), test::direction(75, 0), glass, true},
      {"DielectricAlpha0p2Inside", test::dielectric(1.5, 0.2f), test::direction(150, 0), glass, true},
      {"DielectricAlpha0p5InsidePastCritical", test::dielectric(1.5, 0.5f), test::direction(125, 0),
       glass, true},
      {"DispersiveBk7Alpha0p3", test::dielectric(test::bk7Sellmeier(), 0.3f), test::direction(50, 0),
       bk7, false},
  };
}

INSTANTIATE_TEST_SUITE_P(Materials, BsdfFurnace, ::testing::ValuesIn(furnaceCases()),
                         [](const auto& p) { return p.param.name; });

TEST(BsdfFurnace, SmoothDielectricReflectionPlusTransmissionIsOne) {
  // Each sample's hero weight, with the radiance factor undone, is exactly 1.
  for (IorDesc desc : {IorDesc(1.5), IorDesc(test::bk7Sellmeier())}) {
    Material m = test::dielectric(desc, 0.0f);
    Unscale unscale = dielectricUnscale(desc);
    const WavelengthSample lambda = test::defaultLanes();
    for (double theta : {10.0, 60.0, 89.0, 100.0, 160.0}) {
      Vec3 wo = test::direction(theta, 0);
      TestRng rng(31);
      MeanEstimate w;
      for (int i = 0; i < 10000; ++i) {
        auto s = m.sample({}, wo, test::uniform2(rng), rng.uniform(), lambda);
        ASSERT_TRUE(s);
        w.add(s->f[0] / s->pdf[0] * unscale(wo, s->wi, lambda.lambda[0]));
      }
      EXPECT_NEAR(w.mean(), 1.0, 1e-12) << theta;
      EXPECT_LT(w.standardError(), 1e-12) << theta;
    }
  }
}

}  // namespace
}  // namespace phosphor
