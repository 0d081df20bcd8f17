// The cmis wavelength pdf (DESIGN.md §2) for a scene with an FL11 panel and
// a low-pressure sodium point lamp: its density matches the formula computed
// here independently (trapezoid integrals of the rows, a fine midpoint rule),
// and its samples pass a chi-square test with 0.01 nm bins across the sodium
// D lines (significance test::kChiSquareAlpha, fixed seed).

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/render/lights.h"
#include "integrators/wavelength_samplers.h"
#include "spectral/data_directory.h"
#include "spectral/spectrum_catalog.h"
#include "support/chi_square.h"

namespace phosphor {
namespace {

double trapezoid(const SpectrumTable& t) {
  double s = 0;
  auto l = t.wavelengths();
  auto v = t.values();
  for (std::size_t i = 0; i + 1 < l.size(); ++i) s += 0.5 * (v[i] + v[i + 1]) * (l[i + 1] - l[i]);
  return s;
}

struct TwoLamps : ::testing::Test {
  SpectrumCatalog catalog = SpectrumCatalog::load(dataDirectory());
  Sensor sensor = catalog.loadSensor("CIE1931-2");
  std::vector<TriangleMesh> meshes;
  LightSet lights;
  TwoLamps() {
    TriangleMesh panel;
    panel.positions = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
    panel.indices = {0, 1, 2, 0, 2, 3};
    meshes.push_back(panel);
    AreaLight a;
    a.mesh = 0;
    a.radiance = catalog.loadSpectrum("FL11").scaled(0.01);
    PointLight p{{0, 0, 1}, catalog.loadSpectrum("sodium-lps").scaled(30.0)};
    lights = LightSet({a, p}, meshes);
  }
  // The unnormalised cmis density, written out from DESIGN.md §2.
  double density(double l, double eps, double lightMass) const {
    double s = 0;
    for (const SensorChannel& c : sensor.channels()) s += c.response.eval(l) / trapezoid(c.response);
    double phi = 3.14159265358979323846 * 2.0 * 0.01 * fl11.eval(l) +
                 4 * 3.14159265358979323846 * 30.0 * sodium.eval(l);
    return (1 - eps) * phi * s / lightMass + eps * s / 3.0;
  }
  SpectrumTable sodium = catalog.loadSpectrum("sodium-lps");
  SpectrumTable fl11 = catalog.loadSpectrum("FL11");
};

TEST_F(TwoLamps, CmisDensityIsTheFormulaAndSamplesFollowIt) {
  const double eps = 0.05;
  PiecewiseQuadraticDistribution d = makeCmisDistribution(sensor, lights, eps);
  // ∫ Φ S by a midpoint rule on 0.001 nm cells (independent of the breakpoints).
  auto phiS = [&](double l) {
    double s = 0;
    for (const SensorChannel& c : sensor.channels()) s += c.response.eval(l) / trapezoid(c.response);
    return (3.14159265358979323846 * 2.0 * 0.01 * fl11.eval(l) + 4 * 3.14159265358979323846 * 30.0 * sodium.eval(l)) * s;
  };
  double lightMass = 0;
  const double h = 0.001;
  for (double l = 360 + 0.5 * h; l < 830; l += h) lightMass += phiS(l) * h;
  for (double l = 361; l < 829; l += 0.731)
    EXPECT_NEAR(d.pdf(l), density(l, eps, lightMass), 1e-6 * density(l, eps, lightMass) + 1e-12) << l;

  std::vector<double> edges;
  for (int i = 0; i <= 470; ++i) edges.push_back(360.0 + i);
  for (double e = 588.0; e < 590.6; e += 0.01) edges.push_back(e);
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }),
              edges.end());
  std::vector<double> expected(edges.size() - 1), observed(edges.size() - 1, 0.0);
  const int n = 1'000'000;
  double total = 0;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const int cells = 400;
    double w = (edges[i + 1] - edges[i]) / cells, m = 0;
    for (int k = 0; k < cells; ++k) m += density(edges[i] + (k + 0.5) * w, eps, lightMass) * w;
    expected[i] = m;
    total += m;
  }
  for (double& e : expected) e *= n / total;
  test::TestRng rng(77);
  for (int i = 0; i < n; ++i) {
    double l = d.sample(rng.uniform());
    auto it = std::upper_bound(edges.begin(), edges.end(), l);
    std::size_t b = std::clamp<std::size_t>(it - edges.begin(), 1, observed.size()) - 1;
    observed[b] += 1;
  }
  auto r = test::chiSquareTest(observed, expected);
  EXPECT_GT(r.pValue, test::kChiSquareAlpha) << r.describe();
}

TEST_F(TwoLamps, ExtraSensorChannelsDriveThePdf) {
  // With the α-opic channels beside XYZ, the envelope, and so the pdf,
  // gains the melanopic peak near 490 nm relative to the red.
  Sensor both = combineSensors({sensor, catalog.loadSensor("alpha-opic")});
  PiecewiseQuadraticDistribution xyz = makeCmisDistribution(sensor, lights, 0.05);
  PiecewiseQuadraticDistribution more = makeCmisDistribution(both, lights, 0.05);
  EXPECT_GT(more.pdf(490.0) / more.pdf(610.0), 1.2 * xyz.pdf(490.0) / xyz.pdf(610.0));
}

TEST_F(TwoLamps, EpsilonOneIsTheSensorEnvelopeAndNoLightsFallBackToIt) {
  PiecewiseQuadraticDistribution d = makeCmisDistribution(sensor, lights, 1.0);
  LightSet none;
  PiecewiseQuadraticDistribution e = makeCmisDistribution(sensor, none, 0.05);
  for (double l = 361; l < 829; l += 3.7) {
    double s = sensor.envelope(l) / 3.0;
    EXPECT_NEAR(d.pdf(l), s, 1e-9 * s + 1e-15);
    EXPECT_NEAR(e.pdf(l), s, 1e-9 * s + 1e-15);
  }
  EXPECT_THROW(makeCmisDistribution(sensor, lights, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace phosphor
