// The chi-square harness itself, against published quantiles and a known
// good and a known bad sampler.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/chi_square.h"

namespace phosphor::test {
namespace {

TEST(ChiSquareHarness, SurvivalMatchesPublishedQuantiles) {
  // Upper-tail quantiles of the chi-square distribution (NIST/SEMATECH
  // e-Handbook, table 1.3.6.7.4).
  EXPECT_NEAR(chiSquareSurvival(3.841, 1), 0.05, 1e-4);
  EXPECT_NEAR(chiSquareSurvival(18.307, 10), 0.05, 1e-4);
  EXPECT_NEAR(chiSquareSurvival(23.209, 10), 0.01, 1e-4);
  EXPECT_NEAR(chiSquareSurvival(124.342, 100), 0.05, 1e-4);
  EXPECT_NEAR(chiSquareSurvival(2.0, 2), std::exp(-1.0), 1e-12);  // k = 2 is exponential
  EXPECT_EQ(chiSquareSurvival(0.0, 5), 1.0);
}

TEST(ChiSquareHarness, AcceptsAUniformSamplerAndRejectsASkewedOne) {
  const int bins = 50, n = 200000;
  std::vector<double> good(bins), bad(bins), expected(bins, double(n) / bins);
  TestRng rng(42);
  for (int i = 0; i < n; ++i) {
    double u = rng.uniform();
    good[static_cast<int>(u * bins)] += 1;
    bad[static_cast<int>(std::pow(u, 1.02) * bins)] += 1;  // a 2 % distortion
  }
  EXPECT_GT(chiSquareTest(good, expected).pValue, kChiSquareAlpha);
  EXPECT_LT(chiSquareTest(bad, expected).pValue, kChiSquareAlpha);
}

TEST(ChiSquareHarness, SamplesWhereNoneAreExpectedFail) {
  std::vector<double> observed = {100, 100, 1}, expected = {100.5, 100.5, 0};
  ChiSquareResult r = chiSquareTest(observed, expected);
  EXPECT_EQ(r.impossibleSamples, 1.0);
  EXPECT_EQ(r.pValue, 0.0);
}

}  // namespace
}  // namespace phosphor::test
