// Do measure's standard errors mean what they say? A uniform Lambertian
// rectangle (radiance 1 W·m⁻²·sr⁻¹·nm⁻¹ at every wavelength) facing down
// over receivers facing up, direct lighting only, against Lambert's polygon
// formula (validation/lambert_polygon.h). Over kSeeds independent runs of
// kPoints receivers:
//
// (a) Coverage. Each standard error comes from B = 16 independent batch
//     means, so (estimate − truth)/SE follows Student's t with 15 degrees
//     of freedom: |·| < 1.96 in 93.1 % of the runs, |·| < t₁₅ = 2.131 in
//     95 %. With kSeeds · kPoints = 960 trials the binomial standard
//     deviation of such a fraction is 0.8 %; the test allows 4 of them.
// (b) Calibration. Per receiver, the root mean square of the reported
//     standard errors against the observed standard deviation of the
//     estimates over the seeds: equal within a factor kCalibration (the
//     spread of 60 runs is known to ±9 %; 1.3 allows about 3 of those).
// (c) The i.i.d. formula the batches replace. With as many batches as
//     samples every sample is its own randomisation, the samples are
//     i.i.d., and the standard error is the i.i.d. formula's σ/√n: what
//     the old formula estimated. Against the observed spread of a
//     stratified estimate (two batches, near the old unbatched one) it is
//     many times too large. Printed with the price of 16 batches: their
//     estimate spreads more than one of two (the README quotes both).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "integrators/irradiance/irradiance_measurement.h"
#include "render/render_test_scenes.h"
#include "support/builtin_catalog.h"
#include "validation/lambert_polygon.h"
#include "validation/seed_statistics.h"

namespace phosphor::validation {
namespace {

constexpr int kSeeds = 60, kSpp = 256;
constexpr double kCalibration = 1.3;

struct PanelCase {
  SceneDescription scene;
  std::vector<double> truth;  // lx, per receiver
};

// A 1 × 0.6 m panel at y = 1 facing down; receivers at y = 0 facing up,
// under it, beside it and far off to one side.
PanelCase panelOverReceivers() {
  PanelCase s;
  s.scene = test::emptyScene(8, Vec3(0, 0.5f, 3), Vec3(0, 0, 0), 30.0f);
  ShapeDesc panel;
  panel.geometry = RectangleShape{1.0f, 0.6f};
  panel.toWorld = glm::translate(Mat4(1.0f), Vec3(0, 1, 0)) * glm::rotate(Mat4(1.0f), 1.5707963f, Vec3(1, 0, 0));
  panel.emission = test::emission(SpectrumTable::constant(1.0, 300, 900, "flat"), EmissionUnit::kRadiometric, 1.0);
  s.scene.shapes.push_back(panel);
  // The rotation takes the panel's +z normal to −y and its y axis to z.
  const Polygon polygon = {{-0.5, 1, -0.3}, {0.5, 1, -0.3}, {0.5, 1, 0.3}, {-0.5, 1, 0.3}};
  // Luminance of the flat table: K_m ∫ V dλ, the trapezoid rule exact on V's table.
  SpectrumTable v = test::builtinCatalog().loadSpectrum("V");
  double integralV = 0.0;
  for (std::size_t i = 1; i < v.wavelengths().size(); ++i)
    integralV += 0.5 * (v.values()[i] + v.values()[i - 1]) * (v.wavelengths()[i] - v.wavelengths()[i - 1]);
  const double luminance = 683.002 * integralV;
  const Vec3 points[] = {{0, 0, 0},     {0.3f, 0, 0.1f}, {0.5f, 0, 0.3f}, {0.8f, 0, 0},
                         {1.2f, 0, 0.5f}, {0, 0, 1.5f}, {2.5f, 0, 0},    {-0.4f, 0, -0.7f},
                         {0.2f, 0, 0.25f}, {-1.0f, 0, 0.2f}, {0.1f, 0, -0.35f}, {3.0f, 0, 2.0f},
                         {-0.6f, 0, 0.6f}, {0.45f, 0, -0.05f}, {1.6f, 0, -1.0f}, {-2.0f, 0, -2.0f}};
  for (const Vec3& p : points) {
    s.scene.sensors.points.push_back({"receiver", {}, p, Vec3(0, 1, 0)});
    s.truth.push_back(
        oneSidedPolygonIrradiance(polygon, DVec3(0, -1, 0), DVec3(p.x, p.y, p.z), DVec3(0, 1, 0), luminance));
  }
  return s;
}

IrradianceOptions directLighting(int batches) {
  IrradianceOptions o;
  o.path.maxDepth = 1;
  o.sppOverride = kSpp;
  o.batches = batches;
  return o;
}

struct Runs {
  std::vector<std::vector<double>> estimate, error;  // [receiver][seed], lx
};

Runs measureRuns(const PanelCase& s, int batches) {
  Scene scene(s.scene, test::builtinCatalog());
  Runs out;
  out.estimate.resize(s.truth.size());
  out.error.resize(s.truth.size());
  IrradianceOptions o = directLighting(batches);
  for (int seed = 0; seed < kSeeds; ++seed) {
    o.seed = 5000 + std::uint32_t(seed);
    IrradianceResults res = measureIrradiance(scene, s.scene, test::builtinCatalog(), o);
    for (std::size_t i = 0; i < s.truth.size(); ++i) {
      out.estimate[i].push_back(res.readings[i].mean[res.photopicChannel]);
      out.error[i].push_back(res.readings[i].standardError[res.photopicChannel]);
    }
  }
  return out;
}

double standardDeviation(const std::vector<double>& x) {
  double mean = 0.0, squares = 0.0;
  for (double v : x) mean += v / double(x.size());
  for (double v : x) squares += (v - mean) * (v - mean);
  return std::sqrt(squares / double(x.size() - 1));
}

double rootMeanSquare(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v * v / double(x.size());
  return std::sqrt(s);
}

TEST(SensorStandardErrors, CoverTheClosedFormAndMatchTheSpreadOverSeeds) {
  const PanelCase s = panelOverReceivers();
  const Runs runs = measureRuns(s, kDefaultSensorBatches);
  const int dof = kDefaultSensorBatches - 1;
  const double t95 = studentTCritical(dof, 0.05);
  ASSERT_NEAR(t95, 2.131, 1e-3);
  // P(|T₁₅| < 1.96): 1.96 is the critical value of a two-sided tail of 6.88 %.
  const double expectedAt196 = 0.9312;
  ASSERT_NEAR(studentTCritical(dof, 1.0 - expectedAt196), 1.96, 2e-3);

  int trials = 0, within196 = 0, withinT = 0;
  for (std::size_t i = 0; i < s.truth.size(); ++i) {
    ASSERT_GT(s.truth[i], 0.0) << i;
    for (int k = 0; k < kSeeds; ++k) {
      const double miss = std::abs(runs.estimate[i][k] - s.truth[i]);
      const double se = runs.error[i][k];
      ASSERT_GT(se, 0.0) << i;
      ++trials;
      within196 += miss < 1.96 * se;
      withinT += miss < t95 * se;
    }
    const double spread = standardDeviation(runs.estimate[i]), reported = rootMeanSquare(runs.error[i]);
    std::printf("  receiver %2zu: %9.4f lx, observed spread %.3g lx, reported SE %.3g lx (ratio %.2f)\n", i,
                s.truth[i], spread, reported, reported / spread);
    EXPECT_LT(reported / spread, kCalibration) << "receiver " << i;
    EXPECT_GT(reported / spread, 1.0 / kCalibration) << "receiver " << i;
  }
  const double sigma = std::sqrt(expectedAt196 * (1.0 - expectedAt196) / trials);
  const double at196 = double(within196) / trials, atT = double(withinT) / trials;
  std::printf("  %d runs: |error| < 1.96 SE in %.1f %% (expected %.1f %%), < %.3f SE in %.1f %% (expected 95 %%)\n",
              trials, 100 * at196, 100 * expectedAt196, t95, 100 * atT);
  EXPECT_NEAR(at196, expectedAt196, 4.0 * sigma);
  EXPECT_NEAR(atT, 0.95, 4.0 * std::sqrt(0.95 * 0.05 / trials));
}

TEST(SensorStandardErrors, TheIidFormulaOverstatesTheErrorOfStratifiedSamples) {
  const PanelCase s = panelOverReceivers();
  const Runs iid = measureRuns(s, kSpp);  // one sample per batch: the i.i.d. formula's σ/√n
  const Runs two = measureRuns(s, 2);     // two stratified halves: near the unbatched estimate
  const Runs batched = measureRuns(s, kDefaultSensorBatches);
  double smallest = INFINITY;
  for (std::size_t i = 0; i < s.truth.size(); ++i) {
    const double iidError = rootMeanSquare(iid.error[i]);
    const double spreadTwo = standardDeviation(two.estimate[i]), spread = standardDeviation(batched.estimate[i]);
    std::printf("  receiver %2zu: %9.4f lx: i.i.d. SE %.3g lx; observed spread of 2 batches %.3g lx (i.i.d. SE "
                "%.1f times too large), of 16 batches %.3g lx (%.2f times that of 2)\n",
                i, s.truth[i], iidError, spreadTwo, iidError / spreadTwo, spread, spread / spreadTwo);
    smallest = std::min(smallest, iidError / spreadTwo);
    // The i.i.d. runs are honest about themselves: their SE is their spread.
    const double iidSpread = standardDeviation(iid.estimate[i]);
    EXPECT_LT(iidError / iidSpread, kCalibration) << "receiver " << i;
    EXPECT_GT(iidError / iidSpread, 1.0 / kCalibration) << "receiver " << i;
  }
  EXPECT_GT(smallest, 2.5) << "stratified samples should beat i.i.d. ones well everywhere here (2.8 to 5.6)";
}

}  // namespace
}  // namespace phosphor::validation
