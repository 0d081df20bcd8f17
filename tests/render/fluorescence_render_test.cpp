// Fluorescent transport (docs/fluorescence.md §2) against a closed form
// that the test computes itself, by brute-force quadrature in double over
// the tables (not through Phosphor's kernel or integrals): z-tests at
// test::kZTestSigmas standard errors of the mean over pixels, fixed seeds.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "integrators/wavelength_samplers.h"
#include "render/render_test_scenes.h"
#include "spectral/colorimetry.h"
#include "support/spectrum_fixtures.h"
#include "support/z_test.h"

namespace phosphor::test {
namespace {

// ∫_lo^hi f by the midpoint rule on 0.001 nm cells: blind to the tables' rows.
template <class F>
double midpoint(F f, double lo, double hi) {
  return midpointIntegral(f, lo, hi, static_cast<int>((hi - lo) / 0.001));
}

// A furnace whose wall emits a 365 nm line and fluoresces: excitation 0.9
// on 340-390 nm, emission a band at 445 nm, q = 0.8, and an elastic
// reflectance of 0.5 from 392 nm up (0 in the UV, so ρ + a ≤ 1). Inside,
// the UV radiance is the line itself (nothing re-emits into the UV and
// nothing reflects it), and the visible radiance solves L = ρL + ∫κ L_uv:
//
//   L(λ) = q e(λ) ∫ a(μ) μ L_e(μ) dμ / (N (1 − ρ(λ))),   N = ∫ e(λ) λ dλ,
//
// so the sensor reads K_m ∫ s_c (L_e + L) dλ.
struct FluorescentFurnace {
  SpectrumTable line{{364.0, 365.0, 366.0}, {0.0, 1.0, 0.0}, "365 nm line"};
  SpectrumTable excitation{{339.9, 340.0, 390.0, 390.1}, {0.0, 0.9, 0.9, 0.0}, "excitation"};
  SpectrumTable emission = gaussianBand(445.0, 15.0, 50.0, 0.5);
  SpectrumTable reflectance{{391.0, 392.0, 830.0}, {0.0, 0.5, 0.5}, "elastic"};
  double q = 0.8, scale = 0.01;

  SceneDescription scene() const {
    SceneDescription d = emptyScene(16, Vec3(0.1f, -0.2f, 0.05f), Vec3(0.3f, 0.1f, 1.0f), 90.0f);
    MaterialDesc m;
    m.name = "brightened wall";
    m.model = FluorescentDesc{reflectance, excitation, emission, q, {}, {}};
    d.materials.push_back(m);
    ShapeDesc sphere;
    sphere.geometry = SphereShape{1.0f};
    sphere.material = 0;
    sphere.flipNormals = true;
    sphere.emission = test::emission(line, EmissionUnit::kRadiometric, scale);
    d.shapes.push_back(sphere);
    return d;
  }

  double expected(const SpectrumTable& response) const {
    double n = midpoint([&](double l) { return emission.eval(l) * l; }, 390.0, 500.0);
    double absorbed = midpoint([&](double m) { return excitation.eval(m) * m * scale * line.eval(m); }, 360.0, 370.0);
    double direct = midpoint([&](double l) { return response.eval(l) * scale * line.eval(l); }, 360.0, 370.0);
    double reemitted = midpoint(
        [&](double l) { return response.eval(l) * q * emission.eval(l) * absorbed / (n * (1.0 - reflectance.eval(l))); },
        390.0, 500.0);
    return kKm * (direct + reemitted);
  }
};

class FluorescentFurnaceTest : public ::testing::TestWithParam<WavelengthSampling> {};

TEST_P(FluorescentFurnaceTest, ConvergesToTheClosedForm) {
  FluorescentFurnace f;
  SceneDescription d = f.scene();
  Scene scene(d, catalog());
  WavelengthDistribution wavelengths = makeWavelengthSampler(GetParam(), scene.sensor(), scene.lights(),
                                                             kDefaultCmisEpsilon, scene.materials());
  PathRenderOptions o;
  o.budget.samplesPerPixel = 256;
  o.path.maxDepth = 64;
  o.seed = 11;
  RenderOutcome out = renderPathTraced(scene, wavelengths, o);
  EXPECT_EQ(out.nonFinite, 0u);
  for (std::size_t c = 0; c < 3; ++c) {
    double expected = f.expected(d.sensor.channels()[c].response);
    MeanEstimate e = meanOf(pixels(out.film, c));
    EXPECT_LT(std::abs(zScore(e, expected)), kZTestSigmas) << d.sensor.channels()[c].name << ": " << describe(e, expected);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryWavelengthSampler, FluorescentFurnaceTest,
                         ::testing::Values(WavelengthSampling::kHero, WavelengthSampling::kVisible,
                                           WavelengthSampling::kCmis),
                         [](const ::testing::TestParamInfo<WavelengthSampling>& s) {
                           return std::string(s.param == WavelengthSampling::kHero      ? "Hero"
                                              : s.param == WavelengthSampling::kVisible ? "Visible"
                                                                                        : "Cmis");
                         });

// Without its excitation the same wall is a plain diffuse reflector: the
// visible is black (nothing emits there), and the UV line is all the sensor
// sees, as the closed form's first term says.
TEST(FluorescentFurnace, WithoutExcitationOnlyTheLineRemains) {
  FluorescentFurnace f;
  f.q = 0.0;
  SceneDescription d = f.scene();
  Scene scene(d, catalog());
  WavelengthDistribution hero{UniformWavelengths(scene.sensor().minLambda(), scene.sensor().maxLambda())};
  PathRenderOptions o;
  o.budget.samplesPerPixel = 64;
  o.seed = 3;
  RenderOutcome out = renderPathTraced(scene, hero, o);
  for (std::size_t c = 0; c < 3; ++c) {
    double expected = f.expected(d.sensor.channels()[c].response);
    MeanEstimate e = meanOf(pixels(out.film, c));
    EXPECT_LT(std::abs(zScore(e, expected)), kZTestSigmas) << d.sensor.channels()[c].name << ": " << describe(e, expected);
  }
}

// The closed form on a patch: excitation 0.9 at 340-390 nm, a band
// at 445 nm, q = 0.8, no reflectance, lit at normal incidence by a point
// light whose spectrum is a line at 365 nm, in an otherwise black world.
// Its radiance is L(λ) = κ(365 → λ) E₀ / π = q 0.9 · 365 e(λ) E₀ / (π N),
// the camera reads K_m ∫ s_c L dλ. The camera's field of view is 0.5°, so
// every pixel sees the patch's centre (E varies by under 2·10⁻⁴ over it).
TEST(FluorescentPatch, UnderAUvLineReEmitsTheClosedForm) {
  FluorescentFurnace f;  // its tables
  const double intensity = 2.0, distance = 1.0;
  SceneDescription d = emptyScene(8, Vec3(0.0f, -2.0f, 2.0f), Vec3(0.0f), 0.5f);
  MaterialDesc m;
  m.name = "brightener";
  m.model = FluorescentDesc{SpectrumTable::constant(0.0, 400, 830, "black"), f.excitation, f.emission, f.q, {}, {}};
  d.materials.push_back(m);
  ShapeDesc patch;
  patch.geometry = RectangleShape{1.0f, 1.0f};
  patch.material = 0;
  d.shapes.push_back(patch);
  PointLightDesc uv;
  uv.position = Vec3(0.0f, 0.0f, float(distance));
  uv.emission = test::emission(f.line, EmissionUnit::kRadiometric, intensity);
  d.pointLights.push_back(uv);

  double n = midpoint([&](double l) { return f.emission.eval(l) * l; }, 390.0, 500.0);
  double absorbed = midpoint([&](double mu) { return f.excitation.eval(mu) * mu * intensity * f.line.eval(mu); },
                             360.0, 370.0) / (distance * distance);
  for (WavelengthSampling w : {WavelengthSampling::kHero, WavelengthSampling::kCmis}) {
    Scene scene(d, catalog());
    WavelengthDistribution wavelengths =
        makeWavelengthSampler(w, scene.sensor(), scene.lights(), kDefaultCmisEpsilon, scene.materials());
    PathRenderOptions o;
    o.budget.samplesPerPixel = 256;
    o.path.maxDepth = 4;
    o.seed = 17;
    RenderOutcome out = renderPathTraced(scene, wavelengths, o);
    for (std::size_t c = 0; c < 3; ++c) {
      const SpectrumTable& s = d.sensor.channels()[c].response;
      double expected =
          kKm * midpoint([&](double l) { return s.eval(l) * f.q * f.emission.eval(l) * absorbed / (3.14159265358979323846 * n); }, 390.0,
                         500.0);
      MeanEstimate e = meanOf(pixels(out.film, c));
      EXPECT_LT(std::abs(zScore(e, expected)), kZTestSigmas)
          << (w == WavelengthSampling::kHero ? "hero " : "cmis ") << d.sensor.channels()[c].name << ": "
          << describe(e, expected);
    }
  }
}

// Splitting at the first vertex (path_tracer.cpp, "Splitting") with a
// fluorescent vertex further on: a branch that re-emits changes the tuple
// the path carries, and the next branch must start from the camera's. The
// camera sees only a grey ceiling, black in the UV, over the brightener
// patch of the test above and its 365 nm point light, so all it sees is
// the patch's glow, reflected: every contribution passes the split vertex
// and then a re-emission. Split and unsplit renders must agree in
// expectation (region z-tests); the unsplit estimator is the one the
// closed forms above check.
TEST(FluorescentSplitting, BranchesPastAReemittingVertexKeepTheExpectation) {
  FluorescentFurnace f;  // its tables
  SceneDescription d = emptyScene(24, Vec3(0.0f, 0.0f, 0.2f), Vec3(0.0f, 0.0f, 1.0f), 60.0f);
  MaterialDesc brightener;
  brightener.name = "brightener";
  brightener.model = FluorescentDesc{SpectrumTable::constant(0.0, 400, 830, "black"), f.excitation, f.emission, f.q, {}, {}};
  d.materials.push_back(brightener);
  d.materials.push_back(diffuse("grey above 390 nm", SpectrumTable{{389.0, 391.0, 830.0}, {0.0, 0.8, 0.8}, "grey"}));
  ShapeDesc patch;
  patch.geometry = RectangleShape{2.0f, 2.0f};
  patch.material = 0;
  d.shapes.push_back(patch);
  ShapeDesc ceiling;
  ceiling.geometry = RectangleShape{3.0f, 3.0f};
  ceiling.material = 1;
  ceiling.toWorld = glm::translate(Mat4(1.0f), Vec3(0.0f, 0.0f, 1.0f)) *
                    glm::rotate(Mat4(1.0f), glm::radians(180.0f), Vec3(1.0f, 0.0f, 0.0f));
  d.shapes.push_back(ceiling);
  PointLightDesc uv;
  uv.position = Vec3(0.0f, 0.0f, 0.5f);
  uv.emission = test::emission(f.line, EmissionUnit::kRadiometric, 2.0);
  d.pointLights.push_back(uv);
  Scene scene(d, catalog());
  WavelengthDistribution cmis = makeWavelengthSampler(WavelengthSampling::kCmis, scene.sensor(), scene.lights(),
                                                      kDefaultCmisEpsilon, scene.materials());
  auto renderWith = [&](int branches, std::uint32_t seed) {
    PathRenderOptions o;
    o.budget.samplesPerPixel = 64;
    o.path.maxDepth = 6;
    o.path.firstVertexBranches = branches;
    o.seed = seed;
    RenderOutcome out = renderPathTraced(scene, cmis, o);
    EXPECT_EQ(out.nonFinite, 0u);
    return std::move(out.film);
  };
  Film unsplit = renderWith(1, 41);
  ASSERT_GT(meanOf(pixels(unsplit, 1)).mean(), 0.0);  // the glow reaches the camera
  expectSameExpectation(unsplit, renderWith(3, 42), "1 branch vs 3");
}

}  // namespace
}  // namespace phosphor::test
