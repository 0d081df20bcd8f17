// Delta lobes: the smooth conductor and the smooth dielectric, including
// R + T = 1 once the radiance factor 1/η_rel² is undone, Snell's law, total
// internal reflection and the dispersive lanes of DESIGN.md §3.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/render/materials/fresnel.h"
#include "support/material_fixtures.h"

namespace phosphor {
namespace {

double cosDeg(double deg) { return std::cos(deg * std::numbers::pi / 180.0); }
double sinDeg(double deg) { return std::sin(deg * std::numbers::pi / 180.0); }

TEST(SmoothConductor, MirrorsWithTheFresnelOfEachLane) {
  Material metal = test::conductor(0.0f);
  const auto& model = std::get<ConductorMaterial>(metal.model());
  const WavelengthSample lambda = test::defaultLanes();
  Vec3 wo = test::direction(35, 20);
  auto s = metal.sample({}, wo, Vec2(0.3f, 0.6f), 0.5, lambda);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->delta);
  EXPECT_FALSE(s->dispersive);
  EXPECT_EQ(s->wi, Vec3(-wo.x, -wo.y, wo.z));
  LaneSpectrum fr = model.fresnel(wo.z, lambda);
  for (int j = 0; j < kLanes; ++j) {
    EXPECT_EQ(s->pdf[j], 1.0);
    EXPECT_EQ(s->f[j], fr[j]);
  }
  EXPECT_TRUE(metal.eval({}, wo, s->wi, lambda).isZero());
  EXPECT_TRUE(metal.pdf({}, wo, s->wi, lambda).isZero());
  EXPECT_FALSE(metal.hasNonDeltaLobe());
  EXPECT_FALSE(metal.sample({}, test::direction(150, 0), Vec2(0.5f), 0.5, lambda));  // back side
}

TEST(SmoothDielectric, ReflectionPlusTransmissionIsOne) {
  const double n = 1.5;
  Material glass = test::dielectric(n, 0.0f);
  const WavelengthSample lambda = test::defaultLanes();
  for (double theta : {0.0, 30.0, 70.0, 150.0, 170.0}) {  // > 90: wo inside
    Vec3 wo = test::direction(theta, 40);
    bool outside = wo.z > 0;
    double etaRel = outside ? n : 1 / n;
    double fr = fresnelDielectric(wo.z, n);
    auto r = glass.sample({}, wo, Vec2(0.5f), 0.0, lambda);      // uLobe 0 < F: reflect
    auto t = glass.sample({}, wo, Vec2(0.5f), 0.99999, lambda);  // uLobe > F: refract
    ASSERT_TRUE(r && t) << theta;
    EXPECT_TRUE(r->delta && t->delta);
    EXPECT_FALSE(r->dispersive || t->dispersive);
    EXPECT_EQ(r->wi, Vec3(-wo.x, -wo.y, wo.z));
    // Snell: the refracted direction is on the other side, in the plane of
    // incidence, with n_o sin θ_o = n_i sin θ_i.
    EXPECT_LT(t->wi.z * wo.z, 0.0f) << theta;
    double sinO = std::hypot(wo.x, wo.y), sinI = std::hypot(t->wi.x, t->wi.y);
    EXPECT_NEAR(sinI * etaRel, sinO, 1e-6) << theta;
    if (sinO > 1e-6) {
      EXPECT_NEAR((wo.x * t->wi.x + wo.y * t->wi.y) / (sinO * sinI), -1.0, 1e-6);
    }
    for (int j = 0; j < kLanes; ++j) {
      EXPECT_NEAR(r->f[j], fr, 1e-12);
      EXPECT_NEAR(r->pdf[j], fr, 1e-12);
      EXPECT_NEAR(t->pdf[j], 1 - fr, 1e-12);
      EXPECT_NEAR(t->f[j], (1 - fr) / (etaRel * etaRel), 1e-12);  // radiance: 1/η_rel²
      EXPECT_NEAR(r->pdf[j] + t->pdf[j], 1.0, 1e-12);
      EXPECT_NEAR(r->f[j] + t->f[j] * etaRel * etaRel, 1.0, 1e-12);  // R + T = 1
    }
  }
  EXPECT_FALSE(glass.hasNonDeltaLobe());
  EXPECT_TRUE(glass.eval({}, test::direction(30, 0), test::direction(160, 180), lambda).isZero());
  EXPECT_TRUE(glass.pdf({}, test::direction(30, 0), test::direction(30, 180), lambda).isZero());
}

TEST(SmoothDielectric, TotalInternalReflectionInside) {
  Material glass = test::dielectric(1.5, 0.0f);
  Vec3 wo = test::direction(180 - 50, 0);  // inside, 50° > the critical 41.8°
  auto s = glass.sample({}, wo, Vec2(0.5f), 0.99999, test::defaultLanes());
  ASSERT_TRUE(s);
  EXPECT_EQ(s->wi, Vec3(-wo.x, -wo.y, wo.z));
  for (int j = 0; j < kLanes; ++j) EXPECT_EQ(s->f[j], 1.0);
}

TEST(SmoothDielectric, DispersiveRefractionLeavesTheHeroAlone) {
  Material glass = test::dielectric(test::bk7Sellmeier(), 0.0f);
  Ior ior(test::bk7Sellmeier());
  const WavelengthSample lambda = test::defaultLanes();
  Vec3 wo = test::direction(45, 0);
  auto t = glass.sample({}, wo, Vec2(0.5f), 0.99999, lambda);
  ASSERT_TRUE(t);
  EXPECT_TRUE(t->delta);
  EXPECT_TRUE(t->dispersive);
  double n0 = ior.eval(lambda.lambda[0]), f0 = fresnelDielectric(wo.z, n0);
  EXPECT_NEAR(t->pdf[0], 1 - f0, 1e-12);
  EXPECT_NEAR(t->f[0], (1 - f0) / (n0 * n0), 1e-12);
  EXPECT_NEAR(std::hypot(t->wi.x, t->wi.y) * n0, sinDeg(45), 1e-6);  // refracted at λ_0
  for (int j = 1; j < kLanes; ++j) {
    EXPECT_EQ(t->pdf[j], 0.0) << j;
    EXPECT_EQ(t->f[j], 0.0) << j;
  }
  // Reflection does not depend on λ: every lane keeps its own Fresnel weight.
  auto r = glass.sample({}, wo, Vec2(0.5f), 0.0, lambda);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->dispersive);
  for (int j = 0; j < kLanes; ++j) {
    double fj = fresnelDielectric(cosDeg(45), ior.eval(lambda.lambda[j]));
    EXPECT_GT(r->pdf[j], 0.0);
    EXPECT_NEAR(r->pdf[j], fj, 1e-6);
    EXPECT_EQ(r->f[j], r->pdf[j]);
  }
  EXPECT_NE(r->f[0], r->f[3]);
}

TEST(SmoothDielectric, IndexMatchedRoughInterfaceIsAPassThrough) {
  Material matched = test::dielectric(1.0, 0.4f);
  EXPECT_FALSE(matched.hasNonDeltaLobe());
  Vec3 wo = test::direction(30, 60);
  auto s = matched.sample({}, wo, Vec2(0.2f, 0.7f), 0.5, test::defaultLanes());
  ASSERT_TRUE(s);
  EXPECT_NEAR(glm::length(s->wi + wo), 0.0f, 1e-6f);
  for (int j = 0; j < kLanes; ++j) EXPECT_NEAR(s->f[j] / s->pdf[j], 1.0, 1e-12);
}

}  // namespace
}  // namespace phosphor
