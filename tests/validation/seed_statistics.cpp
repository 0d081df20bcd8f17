#include "validation/seed_statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "support/builtin_catalog.h"

namespace phosphor::validation {

double studentTCritical(int dof, double alpha) {
  const double nu = dof;
  const double pi = 3.14159265358979323846;
  const double c = std::exp(std::lgamma(0.5 * (nu + 1.0)) - std::lgamma(0.5 * nu)) / std::sqrt(nu * pi);
  auto density = [&](double t) { return c * std::pow(1.0 + t * t / nu, -0.5 * (nu + 1.0)); };
  // Two-sided tail 1 − 2 ∫₀ᵗ density (Simpson, 4000 intervals: the density is
  // smooth and the integral is needed to ~1e-12 absolute).
  auto tail = [&](double t) {
    const int n = 4000;
    double h = t / n, s = density(0.0) + density(t);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * density(i * h);
    return 1.0 - 2.0 * s * h / 3.0;
  };
  double lo = 0.0, hi = 200.0;
  for (int i = 0; i < 100; ++i) {
    double mid = 0.5 * (lo + hi);
    (tail(mid) > alpha ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::vector<std::vector<double>> runMeans(const Scene& scene, const SceneDescription& desc,
                                          IrradianceOptions options, int runs) {
  std::vector<std::vector<double>> out;
  const std::uint32_t first = options.seed;
  options.batches = kReplicateBatches;
  for (int r = 0; r < runs; ++r) {
    options.seed = first + static_cast<std::uint32_t>(r);
    IrradianceResults res = measureIrradiance(scene, desc, test::builtinCatalog(), options);
    out.resize(res.readings.size());
    for (std::size_t i = 0; i < res.readings.size(); ++i) out[i].push_back(res.readings[i].mean[res.photopicChannel]);
  }
  return out;
}

std::vector<test::MeanEstimate> measureOverSeeds(const Scene& scene, const SceneDescription& desc,
                                                 IrradianceOptions options, int runs) {
  std::vector<test::MeanEstimate> out;
  for (const std::vector<double>& reading : runMeans(scene, desc, options, runs)) out.push_back(test::meanOf(reading));
  return out;
}

void expectAgreement(const std::vector<Comparison>& comparisons, bool verbose) {
  ASSERT_FALSE(comparisons.empty());
  const double perComparison = kFamilyAlpha / double(comparisons.size());
  double worstT = 0.0, worstRelative = 0.0;
  for (const Comparison& c : comparisons) {
    const test::MeanEstimate& m = c.measured;
    ASSERT_GE(m.count(), 2) << c.what;
    if (c.reference == 0.0) {
      EXPECT_EQ(m.mean(), 0.0) << c.what << ": the lamp cannot reach this receiver";
      continue;
    }
    const double threshold = studentTCritical(int(m.count()) - 1, perComparison);
    const double se = m.standardError();
    const double allowed = threshold * se + c.referenceTolerance * std::abs(c.reference);
    const double error = m.mean() - c.reference, relative = error / c.reference;
    const bool pass = std::abs(error) <= allowed;
    worstT = std::max(worstT, se > 0.0 ? std::abs(error) / se : INFINITY);
    worstRelative = std::max(worstRelative, std::abs(relative));
    EXPECT_TRUE(pass) << c.what << ": measured " << m.mean() << " ± " << se << " lx (" << m.count()
                      << " runs), reference " << c.reference << " lx, relative error " << relative
                      << ", t = " << error / se << ", allowed " << threshold << " SE"
                      << (c.referenceTolerance > 0 ? " + the reference's tolerance" : "");
    EXPECT_LE(threshold * se, c.resolve * std::abs(c.reference))
        << c.what << ": too few samples to resolve a " << 100 * c.resolve << " % error (SE " << se
        << " lx of " << c.reference << " lx)";
    if (verbose)
      std::printf("  %-60s %12.6g %12.6g  rel %+.2e  t %+6.2f (limit %.2f)\n", c.what.c_str(), m.mean(),
                  c.reference, relative, error / se, threshold);
  }
  std::printf("  %zu comparisons: worst |t| %.2f, worst relative error %.2e\n", comparisons.size(), worstT,
              worstRelative);
}

}  // namespace phosphor::validation
