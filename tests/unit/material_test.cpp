// The Material wrapper (core/render/materials/material.h): sides and the two-sided
// flag, and makeMaterial's construction and error reporting.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "core/render/materials/local_directions.h"
#include "spectral/input_error.h"
#include "support/material_fixtures.h"

namespace phosphor {
namespace {

using test::TestRng;

// Field by field: GCC 12 warns falsely (-Wmaybe-uninitialized) on a braced
// MaterialDesc whose SourceLocation is left empty.
template <class Model>
MaterialDesc desc(std::string name, Model model, bool twoSided = false) {
  MaterialDesc d;
  d.name = std::move(name);
  d.model = std::move(model);
  d.twoSided = twoSided;
  return d;
}

TEST(Material, OneSidedFrontOnlyModelsAreBlackFromBehind) {
  const WavelengthSample lambda = test::defaultLanes();
  for (const Material& m : {test::diffuse(0.5), test::conductor(0.3f), test::conductor(0.0f)}) {
    Vec3 back = test::direction(120, 30), front = test::direction(40, 200);
    EXPECT_TRUE(m.eval({}, back, test::direction(130, 10), lambda).isZero());
    EXPECT_TRUE(m.pdf({}, back, test::direction(130, 10), lambda).isZero());
    EXPECT_TRUE(m.eval({}, back, front, lambda).isZero());
    EXPECT_TRUE(m.eval({}, front, back, lambda).isZero());
    EXPECT_FALSE(m.sample({}, back, Vec2(0.3f, 0.4f), 0.5, lambda));
  }
}

TEST(Material, ScatterIsEvalAndSampleExactly) {
  // The path tracer's one call per vertex must give bit for bit what eval
  // toward the light and sample give separately, for every model and side.
  const WavelengthSample lambda = test::defaultLanes();
  for (const Material& m : {test::diffuse(0.5), test::diffuse(0.5, true), test::conductor(0.3f, true),
                            test::conductor(0.0f), test::dielectric(CauchyIor{1.5, 0.0042, 0.0}, 0.2f),
                            test::dielectric(1.5, 0.0f)}) {
    TestRng rng(5);
    for (int i = 0; i < 300; ++i) {
      Vec3 wo = test::uniformDirection(rng), wi = test::uniformDirection(rng);
      Vec2 u = test::uniform2(rng);
      double uLobe = rng.uniform();
      VertexScattering v = m.scatter({}, wo, i % 3 == 0 ? nullptr : &wi, u, uLobe, lambda);
      LaneSpectrum f = i % 3 == 0 ? LaneSpectrum(0.0) : m.eval({}, wo, wi, lambda);
      auto s = m.sample({}, wo, u, uLobe, lambda);
      ASSERT_EQ(v.sampled.has_value(), s.has_value());
      for (int j = 0; j < kLanes; ++j) {
        EXPECT_EQ(v.fLight[j], f[j]);
        if (s) {
          EXPECT_EQ(v.sampled->f[j], s->f[j]);
          EXPECT_EQ(v.sampled->pdf[j], s->pdf[j]);
        }
      }
      if (s) {
        EXPECT_EQ(v.sampled->wi, s->wi);
        EXPECT_EQ(v.sampled->delta, s->delta);
      }
    }
  }
}

TEST(Material, TwoSidedModelsMirrorTheFront) {
  const WavelengthSample lambda = test::defaultLanes();
  for (const Material& m : {test::diffuse(0.5, true), test::conductor(0.3f, true)}) {
    TestRng rng(2);
    for (int i = 0; i < 200; ++i) {
      Vec3 wo = test::uniformDirection(rng), wi = test::uniformDirection(rng);
      Vec3 woBack = otherSide(wo), wiBack = otherSide(wi);
      LaneSpectrum front = m.eval({}, wo, wi, lambda), back = m.eval({}, woBack, wiBack, lambda);
      for (int j = 0; j < kLanes; ++j) EXPECT_EQ(front[j], back[j]);
      EXPECT_EQ(m.pdf({}, wo, wi, lambda)[0], m.pdf({}, woBack, wiBack, lambda)[0]);
      Vec2 u = test::uniform2(rng);
      auto a = m.sample({}, wo, u, 0.5, lambda), b = m.sample({}, woBack, u, 0.5, lambda);
      ASSERT_EQ(a.has_value(), b.has_value());
      if (a) {
        EXPECT_EQ(otherSide(a->wi), b->wi);
      }
    }
  }
}

TEST(Material, DielectricsIgnoreTheTwoSidedFlag) {
  MaterialDesc one = desc("glass", DielectricDesc{1.5, 0.3f}), two = one;
  two.twoSided = true;
  Material a = makeMaterial(one), b = makeMaterial(two);
  Vec3 wo = test::direction(140, 0), wi = test::direction(20, 170);
  EXPECT_GT(a.eval({}, wo, wi, test::defaultLanes())[0], 0.0);  // transmission from inside
  EXPECT_EQ(a.eval({}, wo, wi, test::defaultLanes())[0], b.eval({}, wo, wi, test::defaultLanes())[0]);
}

TEST(Material, MakeMaterialBuildsTheDescribedModel) {
  Material d = makeMaterial(desc("white", DiffuseDesc{test::flatSpectrum(0.8), {}}, true));
  EXPECT_TRUE(std::holds_alternative<DiffuseMaterial>(d.model()));
  EXPECT_TRUE(d.twoSided());
  EXPECT_TRUE(d.hasNonDeltaLobe());
  Material c = makeMaterial(desc("gold", ConductorDesc{test::flatSpectrum(0.2), test::flatSpectrum(3.0), 0.0f}, false));
  EXPECT_TRUE(std::holds_alternative<ConductorMaterial>(c.model()));
  EXPECT_FALSE(c.hasNonDeltaLobe());
  Material g = makeMaterial(desc("glass", DielectricDesc{test::bk7Sellmeier(), 0.1f}, false));
  EXPECT_TRUE(std::holds_alternative<DielectricMaterial>(g.model()));
  EXPECT_TRUE(g.hasNonDeltaLobe());
  EXPECT_TRUE(std::get<DielectricMaterial>(g.model()).ior().dispersive());
}

std::string errorOf(const MaterialDesc& desc) {
  try {
    makeMaterial(desc);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Material, InvalidDescriptionsThrow) {
  EXPECT_NE(errorOf(desc("hot", DiffuseDesc{test::flatSpectrum(1.2), {}}, false)).find("outside [0, 1]"),
            std::string::npos);
  EXPECT_NE(errorOf(desc("m", ConductorDesc{test::flatSpectrum(0.2), test::flatSpectrum(3), -0.1f}, false))
                .find("roughness"),
            std::string::npos);
  EXPECT_NE(errorOf(desc("m", DielectricDesc{1.5, NAN}, false)).find("roughness"), std::string::npos);
  SpectrumTable shortEta({400, 700}, {0.2, 0.3}, "short");
  EXPECT_NE(errorOf(desc("m", ConductorDesc{shortEta, test::flatSpectrum(3), 0.1f}, false)).find("must cover"),
            std::string::npos);
  EXPECT_NE(errorOf(desc("m", ConductorDesc{test::flatSpectrum(0.0), test::flatSpectrum(3), 0.1f}, false))
                .find("must be > 0"),
            std::string::npos);
  EXPECT_NE(errorOf(desc("m", DielectricDesc{0.5, 0.0f}, false)).find("n must be"), std::string::npos);
}

TEST(Material, ErrorsFromAFileNameTheFileLineAndMaterial) {
  MaterialDesc d = desc("gold", ConductorDesc{test::flatSpectrum(0.2), test::flatSpectrum(3), -1.0f});
  d.where.file = "scene.json";
  d.where.line = 12;
  try {
    makeMaterial(d);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "scene.json");
    EXPECT_EQ(e.line(), 12);
    EXPECT_EQ(std::string(e.what()).rfind("scene.json:12: material 'gold': conductor: roughness", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace phosphor
