// The bsdf.h contract, deterministically: sample() returns exactly what
// eval() and pdf() give at the sampled direction, for every lane and every
// non-delta material; lane j's pdf and eval are the hero's when λ_j is the
// hero; everything returned is finite.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "support/material_fixtures.h"

namespace phosphor {
namespace {

using test::TestRng;

struct Case {
  std::string name;
  Material material;
};

std::vector<Case> roughCases() {
  return {
      {"diffuse", test::diffuse(0.7)},
      {"diffuse two-sided", test::diffuse(0.7, true)},
      {"conductor 0.1", test::conductor(0.1f)},
      {"conductor 0.5 two-sided", test::conductor(0.5f, true)},
      {"dielectric 1.5 0.2", test::dielectric(1.5, 0.2f)},
      {"dielectric 1.5 0.5", test::dielectric(1.5, 0.5f)},
      {"dielectric BK7 0.3", test::dielectric(test::bk7Sellmeier(), 0.3f)},
      {"dielectric Cauchy 0.05", test::dielectric(CauchyIor{1.6, 0.05, 0.0}, 0.05f)},
  };
}

bool near(double a, double b, double rel) {
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b));
}

TEST(BsdfSampleConsistency, SampleReturnsEvalAndPdfAtItsDirection) {
  const WavelengthSample lambda = test::defaultLanes();
  const ShadingPoint sp;
  for (const Case& c : roughCases()) {
    TestRng rng(7);
    int succeeded = 0;
    for (int i = 0; i < 4000; ++i) {
      Vec3 wo = test::uniformDirection(rng);
      auto s = c.material.sample(sp, wo, test::uniform2(rng), rng.uniform(), lambda);
      if (!s) continue;
      ++succeeded;
      ASSERT_FALSE(s->delta) << c.name;
      ASSERT_FALSE(s->dispersive) << c.name;
      ASSERT_TRUE(s->f.isFinite() && s->pdf.isFinite()) << c.name;
      ASSERT_GT(s->pdf[0], 0.0) << c.name;
      ASSERT_NEAR(glm::length(s->wi), 1.0f, 1e-5f) << c.name;
      LaneSpectrum f = c.material.eval(sp, wo, s->wi, lambda);
      LaneSpectrum p = c.material.pdf(sp, wo, s->wi, lambda);
      for (int j = 0; j < kLanes; ++j) {
        ASSERT_TRUE(near(s->f[j], f[j], 1e-12)) << c.name << " lane " << j << ": " << s->f[j] << " vs " << f[j];
        ASSERT_TRUE(near(s->pdf[j], p[j], 1e-12)) << c.name << " lane " << j << ": " << s->pdf[j] << " vs " << p[j];
      }
    }
    // One-sided materials fail for wo below (half the directions).
    EXPECT_GT(succeeded, 1500) << c.name;
  }
}

TEST(BsdfSampleConsistency, LaneJIsTheHeroValueWhenLambdaJIsTheHero) {
  const WavelengthSample lambda = test::defaultLanes();
  const ShadingPoint sp;
  for (const Case& c : roughCases()) {
    TestRng rng(11);
    for (int i = 0; i < 500; ++i) {
      Vec3 wo = test::uniformDirection(rng), wi = test::uniformDirection(rng);
      LaneSpectrum f = c.material.eval(sp, wo, wi, lambda), p = c.material.pdf(sp, wo, wi, lambda);
      for (int j = 1; j < kLanes; ++j) {
        WavelengthSample hero = test::withHero(lambda, j);
        ASSERT_TRUE(near(f[j], c.material.eval(sp, wo, wi, hero)[0], 1e-14)) << c.name;
        ASSERT_TRUE(near(p[j], c.material.pdf(sp, wo, wi, hero)[0], 1e-14)) << c.name;
      }
    }
  }
}

TEST(BsdfSampleConsistency, DispersiveRoughDielectricDiffersAcrossLanes) {
  // The point of DESIGN.md §3: a rough dispersive dielectric gives every
  // lane its own nonzero pdf on the hero's transmitted direction.
  Material glass = test::dielectric(test::bk7Sellmeier(), 0.3f);
  const WavelengthSample lambda = test::defaultLanes();
  TestRng rng(3);
  int transmitted = 0;
  for (int i = 0; i < 200; ++i) {
    Vec3 wo = test::direction(40, 10);
    auto s = glass.sample({}, wo, test::uniform2(rng), rng.uniform(), lambda);
    if (!s || s->wi.z > 0) continue;
    ++transmitted;
    for (int j = 1; j < kLanes; ++j) {
      EXPECT_GT(s->pdf[j], 0.0);
      EXPECT_NE(s->pdf[j], s->pdf[0]);
    }
  }
  EXPECT_GT(transmitted, 100);
}

TEST(BsdfSampleConsistency, ConductorFresnelFollowsEachLane) {
  Material metal = test::conductor(0.3f);
  const WavelengthSample lambda = test::defaultLanes();
  Vec3 wo = test::direction(30, 0), wi = test::direction(30, 180);
  LaneSpectrum f = metal.eval({}, wo, wi, lambda);
  const auto& model = std::get<ConductorMaterial>(metal.model());
  LaneSpectrum fr = model.fresnel(std::cos(30.0 * std::numbers::pi / 180.0), lambda);
  for (int j = 1; j < kLanes; ++j) EXPECT_NEAR(f[j] / f[0], fr[j] / fr[0], 1e-6) << j;
  EXPECT_NE(fr[1], fr[0]);
}

}  // namespace
}  // namespace phosphor
