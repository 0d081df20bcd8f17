// Irradiance sensors against closed forms (z-tests at kZTestSigmas standard
// errors, each reading's own): a point source of intensity I at distance d
// gives E = I cos θ / d² at every grid point, in lx through V(λ); under a
// D65 source the melanopic EDI equals the illuminance (CIE S 026's
// definition); and the spectral bins hold the source's spectral
// irradiance.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "integrators/irradiance/irradiance_measurement.h"
#include "integrators/irradiance/irradiance_report.h"
#include "render/render_test_scenes.h"
#include "spectral/alpha_opic.h"
#include "spectral/spectrum_integral.h"
#include "support/alpha_opic_fixtures.h"
#include "support/temp_folder.h"

namespace phosphor::test {
namespace {

// A point light of `intensity` cd at height h above a black floor, with a
// sensor grid at the floor facing up.
SceneDescription pointOverGrid(const SpectrumTable& spectrum, double intensity, float h) {
  SceneDescription d = emptyScene(8, Vec3(0, 5, 5), Vec3(0, 0, 0), 30.0f);
  d.materials.push_back(diffuse("black", SpectrumTable::constant(0.0, 300, 900, "black")));
  ShapeDesc floor;
  floor.geometry = RectangleShape{20, 20};
  floor.material = 0;
  floor.toWorld = glm::rotate(Mat4(1.0f), -1.5707963f, Vec3(1, 0, 0));  // +z to +y
  d.shapes.push_back(floor);
  PointLightDesc light;
  light.position = Vec3(0, h, 0);
  light.emission = emission(spectrum, EmissionUnit::kLuminousIntensity, intensity);
  d.pointLights.push_back(light);
  IrradianceGridDesc grid;
  grid.name = "floor";
  grid.center = Vec3(0.3f, 0.001f, 0.0f);
  grid.normal = Vec3(0, 1, 0);
  grid.width = grid.height = 2.0f;
  grid.spacing = 0.5f;
  grid.columns = grid.rows = 4;
  d.sensors.grids.push_back(grid);
  d.sensors.spp = 64;
  return d;
}

TEST(IrradianceSensors, PointSourceGivesTheInverseSquareCosineLaw) {
  const double intensity = 300.0;
  const float h = 2.0f;
  SceneDescription d = pointOverGrid(catalog().loadSpectrum("LED-B3"), intensity, h);
  Scene scene(d, catalog());
  IrradianceOptions o;
  o.sppOverride = 2048;
  IrradianceResults res = measureIrradiance(scene, d, catalog(), o);
  ASSERT_EQ(res.readings.size(), 16u);
  // Per point, and over all points: the relative deviations are
  // independent, so their mean over its standard error is a z statistic.
  double sumRelative = 0.0, sumVariance = 0.0;
  for (const IrradianceReading& r : res.readings) {
    Vec3 toLight = Vec3(0, h, 0) - r.position;
    double dist = glm::length(toLight), cosTheta = toLight.y / dist;
    double expected = intensity * cosTheta / (dist * dist);
    double e = r.mean[res.photopicChannel], se = r.standardError[res.photopicChannel];
    // One light, no reflections: the noise is the wavelength estimate's.
    EXPECT_LT(std::abs(e - expected), kZTestSigmas * se + 1e-9 * expected)
        << r.row << "," << r.column << ": " << e << " ± " << se << " vs " << expected;
    EXPECT_GT(se, 0.0);
    sumRelative += (e - expected) / expected;
    sumVariance += (se / expected) * (se / expected);
  }
  EXPECT_LT(std::abs(sumRelative / std::sqrt(sumVariance)), kZTestSigmas)
      << "mean relative deviation " << sumRelative / 16 << " ± " << std::sqrt(sumVariance) / 16;
  GridSummary s = summarizeGrid(res, res.grids[0]);
  EXPECT_LT(s.minimum, s.average);
  EXPECT_NEAR(s.uniformity, s.minimum / s.average, 1e-12);
}

TEST(IrradianceSensors, MelanopicEdiOfD65IsTheIlluminance) {
  SceneDescription d = pointOverGrid(catalog().loadSpectrum("D65"), 100.0, 1.5f);
  Scene scene(d, catalog());
  IrradianceResults res = measureIrradiance(scene, d, catalog(), IrradianceOptions{});
  for (const IrradianceReading& r : res.readings) {
    double ev = r.mean[res.photopicChannel];
    for (int a = 0; a < 5; ++a) {
      // Both come from the same samples; their ratio has its own noise,
      // bounded by the two standard errors.
      double bound = kZTestSigmas * (r.standardError[res.photopicChannel] + res.ediError(r, a));
      EXPECT_NEAR(res.edi(r, a), ev, bound) << kAlphaOpicChannels[a];
    }
  }
}

// Rendered: a surface lit by illuminant A or FL12 reads luxpy's α-opic
// EDI / illuminance ratios (within the noise of the ratio, and for FL12 the
// fixture's 0.4 % table difference).
TEST(IrradianceSensors, AlphaOpicEdiOfAAndFl12MatchLuxpy) {
  struct Case {
    const char* illuminant;
    const std::array<double, 5>& expected;
    double tableTolerance;
  };
  for (const Case& c : {Case{"A", kLuxpyDerA, 3e-4}, Case{"FL12", kLuxpyDerF12, 5e-3}}) {
    SceneDescription d = pointOverGrid(catalog().loadSpectrum(c.illuminant), 100.0, 1.5f);
    d.sensors.grids.clear();
    d.sensors.points.push_back({"under", {}, Vec3(0, 0.001f, 0), Vec3(0, 1, 0)});
    d.sensors.spp = 4096;
    Scene scene(d, catalog());
    IrradianceResults res = measureIrradiance(scene, d, catalog(), IrradianceOptions{});
    const IrradianceReading& r = res.readings[0];
    double ev = r.mean[res.photopicChannel], evError = r.standardError[res.photopicChannel];
    for (int a = 0; a < 5; ++a) {
      double ratio = res.edi(r, a) / ev;
      // First-order error of a ratio of two estimates (conservatively as if
      // independent; they share samples and are positively correlated).
      double ratioError = ratio * (res.ediError(r, a) / res.edi(r, a) + evError / ev);
      EXPECT_NEAR(ratio, c.expected[a], kZTestSigmas * ratioError + c.tableTolerance * c.expected[a])
          << c.illuminant << " " << kAlphaOpicChannels[a];
    }
  }
}

TEST(IrradianceSensors, SpectralBinsHoldTheSpectralIrradiance) {
  SpectrumTable fl2 = catalog().loadSpectrum("FL2");
  SceneDescription d = pointOverGrid(fl2, 200.0, 2.0f);
  d.sensors.grids.clear();
  d.sensors.points.push_back({"under", {}, Vec3(0, 0.001f, 0), Vec3(0, 1, 0)});
  d.sensors.spectralBins = 8;
  d.sensors.spectralLo = 400.0;
  d.sensors.spectralHi = 720.0;
  d.sensors.spp = 512;
  Scene scene(d, catalog());
  IrradianceResults res = measureIrradiance(scene, d, catalog(), IrradianceOptions{});
  const IrradianceReading& r = res.readings[0];
  // E_λ = I_λ / d², with I_λ = (I / (K_m ∫ V S)) S(λ) for a source of
  // luminous intensity I and relative spectrum S.
  SpectrumTable v = catalog().loadSensor("V").channels()[0].response;
  double k = 200.0 / (683.002 * integrateProduct(fl2, v)) / (2.0 * 2.0);
  int first = int(res.channels.size()) - 8;
  for (int b = 0; b < 8; ++b) {
    double lo = 400.0 + 40.0 * b;
    SpectrumTable box({lo, lo + 40.0}, {1.0 / 40.0, 1.0 / 40.0}, "box");
    double expected = k * integrateProduct(fl2, box);
    EXPECT_LT(std::abs(r.mean[first + b] - expected), kZTestSigmas * r.standardError[first + b] + 1e-6 * expected)
        << res.channels[first + b] << ": " << r.mean[first + b] << " vs " << expected;
  }
  EXPECT_EQ(res.units[first], "W/m^2/nm");
}

TEST(IrradianceSensors, ReportsAreWritten) {
  SceneDescription d = pointOverGrid(catalog().loadSpectrum("A"), 100.0, 1.5f);
  d.sensors.spp = 16;
  Scene scene(d, catalog());
  IrradianceResults res = measureIrradiance(scene, d, catalog(), IrradianceOptions{});
  testing_support::TempFolder dir;
  writeIrradianceCsv(dir.path() / "s.csv", res);
  writeIrradianceJson(dir.path() / "s.json", res);
  writeGridFalseColor(dir.path() / "floor.png", res, res.grids[0]);
  std::ifstream csv(dir.path() / "s.csv");
  std::string header, line;
  std::getline(csv, header);
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 16);
  EXPECT_NE(header.find("illuminance (lx)"), std::string::npos);
  EXPECT_NE(header.find("melanopic EDI (lx)"), std::string::npos);
  EXPECT_TRUE(std::filesystem::file_size(dir.path() / "s.json") > 100);
  EXPECT_TRUE(std::filesystem::file_size(dir.path() / "floor.png") > 100);
}

}  // namespace
}  // namespace phosphor::test
