// The wavelength samplers against each other on the shipped scenes
// (DESIGN.md §2-3): hero, visible and cmis converge to the same image, and on
// peaky lamps cmis has lower relative MSE than hero at equal sample count.
//
// Unbiasedness. Two independent renders A and B of the same scene give, per
// pixel p, d_p = A_p − B_p with E[d_p] = 0 whatever the pixel's value if both
// estimators are unbiased; the d_p are independent across pixels (each pixel
// has its own scrambling), so the mean of d over a region, divided by its
// standard error, is a z statistic. 4 regions × 3 channels × 3 pairs = 36
// comparisons per scene; |z| < 4.5 each keeps the family-wise false-alarm
// rate below 3e-4 (Bonferroni).
//
// Efficiency. Relative MSE of K independent renders against a converged
// reference; the test asserts only the direction, with a margin of 3
// standard errors of the ratio, and prints the ratio.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/scene/scene_parser.h"
#include "spectral/colorimetry.h"
#include "spectral/spectrum_integral.h"
#include "integrators/wavelength_samplers.h"
#include "render/render_test_scenes.h"
#include "support/z_test.h"

namespace phosphor::test {
namespace {


SceneDescription shippedScene(const char* name, int width, int height) {
  SceneDescription d = parseSceneFile(dataDirectory() / "scenes" / name, catalog());
  d.camera.width = width;
  d.camera.height = height;
  d.camera.crop = {0, 0, 0, 0};
  return d;
}

Film renderWith(const Scene& scene, const std::string& sampler, int spp, std::uint32_t seed, int maxDepth) {
  WavelengthDistribution w = makeWavelengthSampler(*fromName<WavelengthSampling>(sampler), scene.sensor(), scene.lights());
  PathRenderOptions o;
  o.budget.samplesPerPixel = spp;
  o.path.maxDepth = maxDepth;
  o.seed = seed;
  RenderOutcome out = renderPathTraced(scene, w, o);
  EXPECT_EQ(out.nonFinite, 0u) << sampler;
  return std::move(out.film);
}

struct SceneCase {
  const char* file;
  int width, height, spp, maxDepth;
};

std::string caseName(const ::testing::TestParamInfo<SceneCase>& param) {
  std::string n = param.param.file;
  n = n.substr(0, n.find('.'));
  for (char& ch : n)
    if (ch == '-') ch = '_';
  return n;
}

class SamplersAgree : public ::testing::TestWithParam<SceneCase> {};

TEST_P(SamplersAgree, OnEveryRegionAndChannel) {
  const SceneCase& sc = GetParam();
  Scene scene(shippedScene(sc.file, sc.width, sc.height), catalog());
  Film hero = renderWith(scene, "hero", sc.spp, 101, sc.maxDepth);
  Film visible = renderWith(scene, "visible", sc.spp, 202, sc.maxDepth);
  Film cmis = renderWith(scene, "cmis", sc.spp, 303, sc.maxDepth);
  // Agreement of black images would prove nothing.
  double signal = 0;
  for (double v : pixels(cmis, 1)) signal += v;
  ASSERT_GT(signal, 0.0) << sc.file << " renders black";
  expectSameExpectation(cmis, hero, std::string(sc.file) + " cmis vs hero");
  expectSameExpectation(cmis, visible, std::string(sc.file) + " cmis vs visible");
  expectSameExpectation(visible, hero, std::string(sc.file) + " visible vs hero");
}

INSTANTIATE_TEST_SUITE_P(ShippedScenes, SamplersAgree,
                         ::testing::Values(SceneCase{"cornell-fl11.json", 32, 32, 64, 8},
                                           SceneCase{"cornell-d65.json", 32, 32, 64, 8},
                                           SceneCase{"cornell-led.json", 32, 32, 64, 8},
                                           SceneCase{"line-lamps.json", 32, 24, 256, 6},
                                           SceneCase{"laser-plane.json", 32, 32, 256, 4},
                                           SceneCase{"prism-fl11.json", 32, 24, 256, 8},
                                           SceneCase{"lamp-beyond-sensor.json", 32, 24, 64, 6},
                                           // Hard cases for stability (finite output, agreement).
                                           // hero and visible see the bright laser line in few
                                           // samples, so that case needs enough samples for their
                                           // per-pixel estimates to have several hits each.
                                           SceneCase{"hard-narrow-line.json", 32, 24, 256, 6},
                                           SceneCase{"hard-dim-sensor.json", 32, 24, 64, 6},
                                           SceneCase{"hard-closed-box.json", 32, 24, 32, 60},
                                           SceneCase{"hard-bright-line-dim-lamp.json", 32, 24, 2048, 6}),
                         caseName);

// The furnace under a peaky lamp, where the answer is known: every sampler
// converges to K_m ∫ s_c L_e / (1 − a).
TEST(SamplersAgree, WithTheFurnaceClosedFormUnderFl11) {
  const double albedo = 0.5, scale = 0.01;
  SpectrumTable fl11 = catalog().loadSpectrum("FL11");
  SceneDescription d = furnaceScene(fl11, albedo, scale);
  Scene scene(d, catalog());
  for (const char* sampler : {"hero", "visible", "cmis"}) {
    Film f = renderWith(scene, sampler, 32, 7, 100);
    for (std::size_t c = 0; c < 3; ++c) {
      double expected = kKm * scale * integrateProduct(fl11, d.sensor.channels()[c].response) / (1.0 - albedo);
      MeanEstimate e = meanOf(pixels(f, c));
      EXPECT_LT(std::abs(zScore(e, expected)), kComparisonZ) << sampler << " " << d.sensor.channels()[c].name
                                                             << ": " << describe(e, expected);
    }
  }
}

// Relative MSE of the Y channel against a reference, over all pixels.
double relativeMse(const Film& f, const Film& reference) {
  double sum = 0.0;
  int n = 0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      double r = reference.mean(x, y, 1), v = f.mean(x, y, 1);
      sum += (v - r) * (v - r) / (r * r + 1e-2);
      ++n;
    }
  return sum / n;
}

class CmisBeatsHero : public ::testing::TestWithParam<SceneCase> {};

TEST_P(CmisBeatsHero, AtEqualSampleCountOnPeakyLamps) {
  const SceneCase& sc = GetParam();
  Scene scene(shippedScene(sc.file, sc.width, sc.height), catalog());
  Film reference = renderWith(scene, "cmis", 64 * sc.spp, 999, sc.maxDepth);
  MeanEstimate hero, cmis;
  const int renders = 8;
  for (int k = 0; k < renders; ++k) {
    hero.add(relativeMse(renderWith(scene, "hero", sc.spp, 1000 + k, sc.maxDepth), reference));
    cmis.add(relativeMse(renderWith(scene, "cmis", sc.spp, 2000 + k, sc.maxDepth), reference));
  }
  // The ratio's standard error by the delta method; hero's relative MSE is
  // heavy-tailed on line spectra, which this accounts for.
  double ratio = cmis.mean() / hero.mean();
  double ratioSe = ratio * std::hypot(cmis.standardError() / cmis.mean(), hero.standardError() / hero.mean());
  std::printf("[ ratio    ] %s: relative MSE cmis / hero = %.4f ± %.4f (cmis %.4g ± %.2g, hero %.4g ± %.2g)\n",
              sc.file, ratio, ratioSe, cmis.mean(), cmis.standardError(), hero.mean(), hero.standardError());
  EXPECT_LT(ratio + 3.0 * ratioSe, 1.0);
}

INSTANTIATE_TEST_SUITE_P(PeakyScenes, CmisBeatsHero,
                         ::testing::Values(SceneCase{"cornell-fl11.json", 32, 32, 16, 8},
                                           SceneCase{"cornell-led.json", 32, 32, 16, 8},
                                           SceneCase{"line-lamps.json", 32, 24, 16, 6},
                                           SceneCase{"laser-plane.json", 32, 32, 16, 4},
                                           SceneCase{"hard-narrow-line.json", 32, 24, 16, 6}),
                         caseName);

// On the smooth D65 scene cmis is not worse than hero beyond noise.
TEST(CmisBeatsHero, IsNotWorseOnTheSmoothD65Scene) {
  Scene scene(shippedScene("cornell-d65.json", 32, 32), catalog());
  Film reference = renderWith(scene, "hero", 1024, 998, 8);
  MeanEstimate hero, cmis;
  for (int k = 0; k < 8; ++k) {
    hero.add(relativeMse(renderWith(scene, "hero", 16, 3000 + k, 8), reference));
    cmis.add(relativeMse(renderWith(scene, "cmis", 16, 4000 + k, 8), reference));
  }
  std::printf("[ ratio    ] cornell-d65.json: relative MSE cmis / hero = %.3f\n", cmis.mean() / hero.mean());
  EXPECT_LT(cmis.mean(), hero.mean() + 3.0 * std::hypot(cmis.standardError(), hero.standardError()));
}

}  // namespace
}  // namespace phosphor::test
