// The spectral path tracer against closed forms (z-tests at
// test::kZTestSigmas standard errors of the mean over pixels, fixed seeds).

#include <gtest/gtest.h>

#include <oneapi/tbb/global_control.h>

#include "integrators/wavelength_samplers.h"
#include "render/render_test_scenes.h"
#include "spectral/colorimetry.h"
#include "spectral/spectrum_integral.h"
#include "support/z_test.h"

namespace phosphor::test {
namespace {

// Inside a closed sphere whose surface emits L_e and reflects diffusely
// with albedo a, the radiance is L_e / (1 − a) in every direction at every
// wavelength (the furnace); the sensor then reads K_m ∫ s_c L_e / (1 − a).
TEST(ClosedFormRender, FurnaceSphere) {
  const double albedo = 0.6, scale = 0.01;
  SpectrumTable d65 = catalog().loadSpectrum("D65");
  SceneDescription d = furnaceScene(d65, albedo, scale);
  Film film = render(d, 32, 200);
  for (std::size_t c = 0; c < 3; ++c) {
    double expected = kKm * scale * integrateProduct(d65, d.sensor.channels()[c].response) / (1.0 - albedo);
    MeanEstimate e = meanOf(pixels(film, c));
    EXPECT_LT(std::abs(zScore(e, expected)), kZTestSigmas) << d.sensor.channels()[c].name << ": " << describe(e, expected);
  }
}

// Splitting at the first vertex (PathSettings::firstVertexBranches) keeps
// the furnace's radiance for any number of branches: in the furnace every
// bounce's light is indirect, so each branch carries most of the estimate.
// The default (2) is FurnaceSphere's; 1 does not split. A split render is
// a different estimator, so the same seed gives a different film.
class SplitFurnace : public ::testing::TestWithParam<int> {};

TEST_P(SplitFurnace, KeepsTheFurnaceRadiance) {
  const double albedo = 0.7, scale = 0.01;
  SpectrumTable fl11 = catalog().loadSpectrum("FL11");
  Scene scene(furnaceScene(fl11, albedo, scale), catalog());
  auto renderWith = [&](int branches) {
    PathRenderOptions o;
    o.budget.samplesPerPixel = 32;
    o.path.maxDepth = 200;
    o.path.firstVertexBranches = branches;
    o.seed = 8;
    WavelengthDistribution cmis = makeWavelengthSampler(WavelengthSampling::kCmis, scene.sensor(), scene.lights(),
                                                        kDefaultCmisEpsilon, scene.materials());
    RenderOutcome out = renderPathTraced(scene, cmis, o);
    EXPECT_EQ(out.nonFinite, 0u);
    return out;
  };
  RenderOutcome out = renderWith(GetParam());
  for (std::size_t c = 0; c < 3; ++c) {
    double expected = kKm * scale * integrateProduct(fl11, scene.sensor().channels()[c].response) / (1.0 - albedo);
    MeanEstimate e = meanOf(pixels(out.film, c));
    EXPECT_LT(std::abs(zScore(e, expected)), kZTestSigmas) << scene.sensor().channels()[c].name << ": " << describe(e, expected);
  }
  if (GetParam() != 1) {
    EXPECT_NE(out.film.sums(), renderWith(1).film.sums());
  }
}

INSTANTIATE_TEST_SUITE_P(Branches, SplitFurnace, ::testing::Values(1, 3, 16));

// A smooth, lossless, dispersive glass ball inside the furnace changes
// nothing: radiance stays L_e / (1 − a) everywhere outside the glass (it is
// η² times that inside). This exercises dispersion both ways: MIS across
// lanes, and terminating the secondary lanes.
class FurnaceWithGlass : public ::testing::TestWithParam<DispersionMode> {};

TEST_P(FurnaceWithGlass, KeepsTheFurnaceRadiance) {
  const double albedo = 0.5, scale = 0.01;
  SceneDescription d = emptyScene(16, Vec3(0.0f, 0.0f, -0.8f), Vec3(0.0f, 0.0f, 1.0f), 60.0f);
  d.materials.push_back(diffuse("grey", SpectrumTable::constant(albedo, 300, 900, "albedo")));
  d.materials.push_back(bk7Glass("bk7", 0.0f));
  ShapeDesc sphere;
  sphere.geometry = SphereShape{1.0f};
  sphere.material = 0;
  sphere.flipNormals = true;
  SpectrumTable d65 = catalog().loadSpectrum("D65");
  sphere.emission = emission(d65, EmissionUnit::kRadiometric, scale);
  d.shapes.push_back(sphere);
  ShapeDesc ball;
  ball.geometry = SphereShape{0.4f};
  ball.material = 1;
  d.shapes.push_back(ball);

  Scene scene(d, catalog());
  WavelengthDistribution hero{UniformWavelengths(scene.sensor().minLambda(), scene.sensor().maxLambda())};
  PathRenderOptions o;
  o.budget.samplesPerPixel = 64;
  o.path.maxDepth = 200;
  o.path.dispersion = GetParam();
  o.seed = 5;
  RenderOutcome out = renderPathTraced(scene, hero, o);
  EXPECT_EQ(out.nonFinite, 0u);
  for (std::size_t c = 0; c < 3; ++c) {
    double expected = kKm * scale * integrateProduct(d65, d.sensor.channels()[c].response) / (1.0 - albedo);
    MeanEstimate e = meanOf(pixels(out.film, c));
    EXPECT_LT(std::abs(zScore(e, expected)), kZTestSigmas) << d.sensor.channels()[c].name << ": " << describe(e, expected);
  }
}

INSTANTIATE_TEST_SUITE_P(BothDispersionModes, FurnaceWithGlass,
                         ::testing::Values(DispersionMode::kMis, DispersionMode::kTerminateSecondary),
                         [](const ::testing::TestParamInfo<DispersionMode>& mode) {
                           return mode.param == DispersionMode::kMis ? std::string("Mis") : std::string("Terminate");
                         });

// Rough dispersive glass: MIS keeps every lane alive with its own pdf, the
// terminate option keeps only the hero from the glass on. Both are unbiased,
// so they agree in expectation (region z-tests), and they are different
// estimators, so the same seed gives different films.
TEST(Dispersion, RoughDispersiveGlassTerminatedAgreesWithMis) {
  SceneDescription d = furnaceScene(catalog().loadSpectrum("FL11"), 0.5, 0.01);
  d.camera.width = d.camera.height = 32;
  d.materials.push_back(bk7Glass("rough-bk7", 0.3f));
  ShapeDesc ball;
  ball.geometry = SphereShape{0.5f};
  ball.material = 1;
  ball.toWorld = glm::translate(Mat4(1.0f), Vec3(0.2f, 0.0f, 0.3f));
  d.shapes.push_back(ball);
  Scene scene(d, catalog());
  WavelengthDistribution hero{UniformWavelengths(scene.sensor().minLambda(), scene.sensor().maxLambda())};
  auto renderMode = [&](DispersionMode mode, std::uint32_t seed) {
    PathRenderOptions o;
    o.budget.samplesPerPixel = 64;
    o.path.maxDepth = 50;
    o.path.dispersion = mode;
    o.seed = seed;
    RenderOutcome out = renderPathTraced(scene, hero, o);
    EXPECT_EQ(out.nonFinite, 0u);
    return std::move(out.film);
  };
  Film mis = renderMode(DispersionMode::kMis, 21), terminate = renderMode(DispersionMode::kTerminateSecondary, 22);
  expectSameExpectation(mis, terminate, "rough BK7, mis vs terminate");
  EXPECT_NE(renderMode(DispersionMode::kMis, 23).sums(), renderMode(DispersionMode::kTerminateSecondary, 23).sums());
}

// An emitter seen directly has the luminance the user asked for.
TEST(ClosedFormRender, EmitterSeenDirectlyHasItsLuminance) {
  SceneDescription d = emptyScene(16, Vec3(0, 0, 3), Vec3(0, 0, 0), 20.0f);
  ShapeDesc panel;
  panel.geometry = RectangleShape{4, 4};
  panel.emission = emission(catalog().loadSpectrum("FL11"), EmissionUnit::kLuminance, 1000.0);
  d.shapes.push_back(panel);
  Film film = render(d, 16, 4);
  MeanEstimate y = meanOf(pixels(film, 1));
  EXPECT_LT(std::abs(zScore(y, 1000.0)), kZTestSigmas) << describe(y, 1000.0);
}

// With extra sensor channels, an emitter seen directly reads, in every
// channel, the exact integral scale_c ∫ s_c L dλ: luminance in Y, and the
// CIE S 026 melanopic radiance beside it.
TEST(ClosedFormRender, ExtraSensorChannelsReadTheirExactIntegrals) {
  SceneDescription d = emptyScene(16, Vec3(0, 0, 3), Vec3(0, 0, 0), 20.0f);
  d.sensor = combineSensors({catalog().loadSensor("CIE1931-2"), catalog().loadSensor("alpha-opic")});
  ShapeDesc panel;
  panel.geometry = RectangleShape{4, 4};
  SpectrumTable fl11 = catalog().loadSpectrum("FL11");
  panel.emission = emission(fl11, EmissionUnit::kLuminance, 1000.0);
  d.shapes.push_back(panel);
  Scene scene(d, catalog());
  WavelengthDistribution cmis{makeCmisDistribution(scene.sensor(), scene.lights(), 0.05)};
  PathRenderOptions o;
  o.budget.samplesPerPixel = 16;
  o.path.maxDepth = 2;
  Film film = renderPathTraced(scene, cmis, o).film;
  double scale = 1000.0 / (kKm * integrateProduct(fl11, catalog().loadSpectrum("V")));
  for (const char* name : {"Y", "melanopic", "s_cone"}) {
    int c = scene.sensor().find(name);
    ASSERT_GE(c, 0) << name;
    const SensorChannel& ch = scene.sensor().channels()[c];
    double expected = ch.scale * scale * integrateProduct(fl11, ch.response);
    MeanEstimate e = meanOf(pixels(film, std::size_t(c)));
    EXPECT_LT(std::abs(zScore(e, expected)), kZTestSigmas) << name << ": " << describe(e, expected);
  }
  EXPECT_NEAR(meanOf(pixels(film, std::size_t(scene.sensor().find("Y")))).mean(), 1000.0, 20.0);
}

// A point light of I_v cd at height h above a diffuse plane of reflectance
// ρ: straight below it the illuminance is I_v / h² lux and the luminance
// ρ I_v / (π h²) cd/m².
TEST(ClosedFormRender, PointLightOverADiffusePlane) {
  const double intensity = 500.0, h = 2.0, rho = 0.7;
  SceneDescription d = emptyScene(64, Vec3(0, 0, 1), Vec3(0, 0, 0), 2.0f);
  d.materials.push_back(diffuse("grey", SpectrumTable::constant(rho, 300, 900, "rho")));
  ShapeDesc plane;
  plane.geometry = RectangleShape{100, 100};
  plane.material = 0;
  d.shapes.push_back(plane);
  PointLightDesc light;
  light.position = Vec3(0, 0, float(h));
  light.emission = emission(catalog().loadSpectrum("LED-B3"), EmissionUnit::kLuminousIntensity, intensity);
  d.pointLights.push_back(light);
  Film film = render(d, 8, 1);
  // The central pixels see points whose illuminance is within 6e-5 of the
  // value at the foot of the light: far below the noise.
  const double expected = rho * intensity / (3.14159265358979323846 * h * h);
  MeanEstimate y = meanOf(pixels(film, 1, 16, 16, 48, 48));
  EXPECT_LT(std::abs(zScore(y, expected)), kZTestSigmas) << describe(y, expected);
}

TEST(RenderDeterminism, SameSeedSameFilmForAnyThreadCount) {
  SceneDescription d = emptyScene(24, Vec3(0.1f, -0.2f, 0.05f), Vec3(0.3f, 0.1f, 1.0f), 70.0f);
  d.materials.push_back(diffuse("grey", SpectrumTable({400, 700}, {0.2, 0.9}, "ramp")));
  ShapeDesc sphere;
  sphere.geometry = SphereShape{1.0f};
  sphere.material = 0;
  sphere.flipNormals = true;
  sphere.emission = emission(catalog().loadSpectrum("FL2"), EmissionUnit::kRadiometric, 0.01);
  d.shapes.push_back(sphere);
  Film one = [&] {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    return render(d, 4, 8, 42);
  }();
  Film two = [&] {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    return render(d, 4, 8, 42);
  }();
  EXPECT_EQ(one.sums(), two.sums());
  Film other = render(d, 4, 8, 43);
  EXPECT_NE(one.sums(), other.sums());
}

}  // namespace
}  // namespace phosphor::test
