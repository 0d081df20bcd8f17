// Chi-square tests for every wavelength distribution (DESIGN.md §2), with
// expected bin masses from independent truth: closed forms for uniform and
// visible, the exact trapezoid area of a piecewise-linear table for the line,
// and a fine double-precision midpoint rule for FL11 × CMF. Significance
// kChiSquareAlpha per test; fixed seeds.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "spectral/data_directory.h"
#include "spectral/spectrum_catalog.h"
#include "spectral/wavelength_distribution.h"
#include "support/chi_square.h"

namespace phosphor {
namespace {

using test::chiSquareTest;
using test::kChiSquareAlpha;

constexpr int kSamples = 1'000'000;

// Bins samples drawn with `draw` into [edges[i], edges[i+1]) and tests them
// against expected probabilities.
test::ChiSquareResult runChiSquare(const std::vector<double>& edges,
                                   const std::vector<double>& probability,
                                   const std::function<double(test::TestRng&)>& draw,
                                   unsigned long long seed) {
  std::vector<double> observed(probability.size(), 0.0), expected(probability.size());
  for (std::size_t i = 0; i < probability.size(); ++i) expected[i] = probability[i] * kSamples;
  test::TestRng rng(seed);
  double outside = 0;
  for (int i = 0; i < kSamples; ++i) {
    double l = draw(rng);
    auto it = std::upper_bound(edges.begin(), edges.end(), l);
    if (it == edges.begin() || (it == edges.end() && l > edges.back())) { ++outside; continue; }
    std::size_t b = std::min<std::size_t>(it - edges.begin() - 1, observed.size() - 1);
    observed[b] += 1;
  }
  test::ChiSquareResult r = chiSquareTest(observed, expected);
  r.impossibleSamples += outside;
  if (outside > 0) r.pValue = 0;
  return r;
}

std::vector<double> uniformEdges(double lo, double hi, int n) {
  std::vector<double> e(n + 1);
  for (int i = 0; i <= n; ++i) e[i] = lo + (hi - lo) * i / n;
  return e;
}

// Bin probabilities from a CDF given in closed form.
std::vector<double> fromCdf(const std::vector<double>& edges, const std::function<double(double)>& cdf) {
  std::vector<double> p(edges.size() - 1);
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) p[i] = cdf(edges[i + 1]) - cdf(edges[i]);
  return p;
}

TEST(WavelengthChiSquare, Uniform) {
  WavelengthDistribution d{UniformWavelengths(360, 830)};
  auto edges = uniformEdges(360, 830, 200);
  auto p = fromCdf(edges, [](double l) { return (l - 360) / 470; });
  auto r = runChiSquare(edges, p, [&](test::TestRng& g) { return d.sample(g.uniform()); }, 1);
  EXPECT_GT(r.pValue, kChiSquareAlpha) << r.describe();
}

TEST(WavelengthChiSquare, Visible) {
  WavelengthDistribution d{VisibleWavelengths()};
  // Closed form: P(λ) ∝ tanh(0.0072 (λ − 538)).
  auto raw = [](double l) { return std::tanh(0.0072 * (l - 538.0)); };
  auto cdf = [&](double l) { return (raw(l) - raw(360)) / (raw(830) - raw(360)); };
  auto edges = uniformEdges(360, 830, 200);
  auto r = runChiSquare(edges, fromCdf(edges, cdf),
                        [&](test::TestRng& g) { return d.sample(g.uniform()); }, 2);
  EXPECT_GT(r.pValue, kChiSquareAlpha) << r.describe();
  // And the density is the derivative of that CDF.
  for (double l = 361; l < 830; l += 7.3)
    EXPECT_NEAR(d.pdf(l), (cdf(l + 1e-4) - cdf(l - 1e-4)) / 2e-4, 1e-8);
}

// Exact area of a piecewise-linear function (given by its rows) over [a, b].
double tableMass(const std::vector<double>& x, const std::vector<double>& y, double a, double b) {
  double sum = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    double lo = std::max(a, x[i]), hi = std::min(b, x[i + 1]);
    if (hi <= lo) continue;
    auto at = [&](double l) { return y[i] + (y[i + 1] - y[i]) * (l - x[i]) / (x[i + 1] - x[i]); };
    sum += 0.5 * (at(lo) + at(hi)) * (hi - lo);
  }
  return sum;
}

class NarrowLine : public ::testing::TestWithParam<double> {};

TEST_P(NarrowLine, IsFoundWhereverItSits) {
  // A triangle of FWHM 0.05 nm and height 1000 on a continuum of 0.02: 84 %
  // of the mass is in the line. Bins: 1 nm across the range, 0.005 nm across
  // the line, so the test sees the line's shape, not just its mass.
  const double c = GetParam();
  std::vector<double> x = {360, c - 0.05, c, c + 0.05, 830}, y = {0.02, 0.02, 1000.02, 0.02, 0.02};
  auto d = PiecewiseQuadraticDistribution::fromTable(SpectrumTable(x, y, "line"));
  std::vector<double> edges = uniformEdges(360, 830, 470);
  for (double e = c - 0.06; e < c + 0.06; e += 0.005) edges.push_back(e);
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end(),
                          [](double a, double b) { return std::abs(a - b) < 1e-9; }),
              edges.end());
  double total = tableMass(x, y, 360, 830);
  std::vector<double> p(edges.size() - 1);
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) p[i] = tableMass(x, y, edges[i], edges[i + 1]) / total;
  auto r = runChiSquare(edges, p, [&](test::TestRng& g) { return d.sample(g.uniform()); }, 3);
  EXPECT_GT(r.pValue, kChiSquareAlpha) << "line at " << c << ": " << r.describe();
}

INSTANTIATE_TEST_SUITE_P(AcrossTheVisible, NarrowLine,
                         ::testing::Values(360.06, 404.656, 487.123456, 589.0, 699.999, 829.94));

struct Fl11TimesCmf {
  SpectrumTable fl11, ybar;
  Sensor xyz;
  Fl11TimesCmf()
      : fl11(catalog().loadSpectrum("FL11")),
        ybar(catalog().loadSensor("CIE1931-2").channels()[1].response),
        xyz(catalog().loadSensor("CIE1931-2")) {}
  static const SpectrumCatalog& catalog() {
    static const SpectrumCatalog c = SpectrumCatalog::load(dataDirectory());
    return c;
  }
  // Bin probabilities of f by a midpoint rule with 2000 cells per bin.
  static std::vector<double> probabilities(const std::vector<double>& edges,
                                           const std::function<double(double)>& f) {
    std::vector<double> p(edges.size() - 1);
    double total = 0;
    for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
      const int n = 2000;
      double h = (edges[i + 1] - edges[i]) / n, s = 0;
      for (int k = 0; k < n; ++k) s += f(edges[i] + (k + 0.5) * h);
      p[i] = s * h;
      total += p[i];
    }
    for (double& v : p) v /= total;
    return p;
  }
};

TEST(WavelengthChiSquare, ProductOfFl11AndYBar) {
  Fl11TimesCmf s;
  auto d = PiecewiseQuadraticDistribution::fromProduct(s.fl11, s.ybar);
  auto edges = uniformEdges(d.minValue(), d.maxValue(), 400);
  auto p = Fl11TimesCmf::probabilities(edges, [&](double l) { return s.fl11.eval(l) * s.ybar.eval(l); });
  auto r = runChiSquare(edges, p, [&](test::TestRng& g) { return d.sample(g.uniform()); }, 4);
  EXPECT_GT(r.pValue, kChiSquareAlpha) << r.describe();
}

// FL11 times the whole CIE 1931 sensor envelope (x̄ + ȳ + z̄, each
// normalised): the shape the cmis pdf takes for a one-lamp scene. Every lane
// of the rotated tuple must have this marginal.
TEST(WavelengthChiSquare, EveryLaneOfTheTupleHasTheMarginal) {
  Fl11TimesCmf s;
  std::vector<double> x = s.xyz.breakpoints();
  for (double l : s.fl11.wavelengths()) x.push_back(l);
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
  x.erase(std::remove_if(x.begin(), x.end(),
                         [&](double l) { return l < s.fl11.minLambda() || l > s.fl11.maxLambda(); }),
          x.end());
  auto f = [&](double l) { return s.fl11.eval(l) * s.xyz.envelope(l); };
  WavelengthDistribution d{PiecewiseQuadraticDistribution(x, f)};
  auto edges = uniformEdges(d.minValue(), d.maxValue(), 400);
  auto p = Fl11TimesCmf::probabilities(edges, f);
  for (int lane = 0; lane < kLanes; ++lane) {
    auto r = runChiSquare(
        edges, p, [&](test::TestRng& g) { return d.sampleTuple(g.uniform()).lambda[lane]; },
        10 + lane);
    EXPECT_GT(r.pValue, kChiSquareAlpha) << "lane " << lane << ": " << r.describe();
  }
}

TEST(WavelengthTuple, LanesAreRotationsInCdfSpace) {
  // λ_j = P⁻¹((u + j/n) mod 1), each with its marginal pdf (DESIGN.md §2).
  WavelengthDistribution d{VisibleWavelengths()};
  test::TestRng rng(5);
  for (int i = 0; i < 1000; ++i) {
    double u = rng.uniform();
    WavelengthSample s = d.sampleTuple(u);
    for (int j = 0; j < kLanes; ++j) {
      double expected = std::fmod(u + double(j) / kLanes, 1.0);
      EXPECT_NEAR(d.cdf(s.lambda[j]), expected, 1e-9);
      EXPECT_DOUBLE_EQ(s.pdf[j], d.pdf(s.lambda[j]));
    }
  }
}

}  // namespace
}  // namespace phosphor
