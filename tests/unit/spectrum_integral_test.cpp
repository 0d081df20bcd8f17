// Exact integration against closed forms, and against a brute-force
// double-precision quadrature that does not use the breakpoint structure.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "spectral/spectrum_integral.h"
#include "support/chi_square.h"

namespace phosphor {
namespace {

// "Exact" means exact up to rounding: evaluating λ − 100 near 100 nm costs a
// few ulps of 100, about 1e-14 relative here.
constexpr double kRounding = 1e-13;
#define EXPECT_EXACT(a, b) EXPECT_NEAR(a, b, kRounding * std::abs(b))

// Wavelengths must be positive, so the unit interval sits at [100, 101] nm.
SpectrumTable line01() { return SpectrumTable({100.0, 101.0}, {0.0, 1.0}, "x"); }

TEST(SpectrumIntegral, PowersOfALineMatchClosedForms) {
  SpectrumTable x = line01();
  EXPECT_EXACT(integrate(x), 1.0 / 2);
  EXPECT_EXACT(integrateProduct(x, x), 1.0 / 3);
  EXPECT_EXACT(integrateProduct(x, x, x), 1.0 / 4);
  EXPECT_EXACT(integrateProduct({&x, &x, &x, &x}), 1.0 / 5);
  EXPECT_EXACT(integrateProduct({&x, &x, &x, &x, &x}), 1.0 / 6);
  EXPECT_THROW(integrateProduct({&x, &x, &x, &x, &x, &x}), std::invalid_argument);
}

TEST(SpectrumIntegral, ProductOfRisingAndFallingLines) {
  // ∫_0^1 x (1 - x) dx = 1/6
  SpectrumTable down({100.0, 101.0}, {1.0, 0.0}, "1-x");
  EXPECT_EXACT(integrateProduct(line01(), down), 1.0 / 6);
}

TEST(SpectrumIntegral, OnlyTheOverlapOfSupportsCounts) {
  // a = x - 100 on [100, 102], b = 1 on [101, 103]: ∫_1^2 x dx = 3/2.
  SpectrumTable a({100.0, 102.0}, {0.0, 2.0}, "a");
  SpectrumTable b({101.0, 103.0}, {1.0, 1.0}, "b");
  EXPECT_EXACT(integrateProduct(a, b), 1.5);
  // Disjoint supports integrate to zero.
  SpectrumTable c({105.0, 106.0}, {1.0, 1.0}, "c");
  EXPECT_EQ(integrateProduct(a, c), 0.0);
}

TEST(SpectrumIntegral, JumpsAtTheEndOfASupportAreExact) {
  // 1 on [100, 101] times 2 on [100.5, 102]: the product is 2 on [100.5, 101].
  SpectrumTable a({100.0, 101.0}, {1.0, 1.0}, "a");
  SpectrumTable b({100.5, 102.0}, {2.0, 2.0}, "b");
  EXPECT_EXACT(integrateProduct(a, b), 1.0);
}

TEST(SpectrumIntegral, RandomTablesMatchBruteForceQuadrature) {
  test::TestRng rng(20261213);
  auto randomTable = [&](const char* name) {
    std::vector<double> l, v;
    double x = 380.0 + 20.0 * rng.uniform();
    while (x < 780.0) {
      l.push_back(x);
      v.push_back(rng.uniform());
      x += 0.05 + 15.0 * rng.uniform();
    }
    return SpectrumTable(l, v, name);
  };
  for (int trial = 0; trial < 3; ++trial) {
    SpectrumTable a = randomTable("a"), b = randomTable("b"), c = randomTable("c");
    // Composite midpoint rule over the common support (so no jump falls
    // inside a cell), 2 million cells; its error is O(h²) per kink, far below
    // the tolerance.
    const int n = 2'000'000;
    const double lo = std::max({a.minLambda(), b.minLambda(), c.minLambda()});
    const double hi = std::min({a.maxLambda(), b.maxLambda(), c.maxLambda()});
    const double h = (hi - lo) / n;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      double l = lo + (i + 0.5) * h;
      sum += a.eval(l) * b.eval(l) * c.eval(l);
    }
    sum *= h;
    EXPECT_NEAR(integrateProduct(a, b, c), sum, 1e-7 * sum) << "trial " << trial;
  }
}

TEST(SpectrumIntegral, UnionBreakpointsAreSortedUniqueAndClipped) {
  SpectrumTable a({1.0, 2.0, 3.0}, {0, 0, 0}, "a"), b({2.0, 2.5, 9.0}, {0, 0, 0}, "b");
  const SpectrumTable* both[] = {&a, &b};
  std::vector<double> x = unionBreakpoints(both, 1.5, 3.0);
  EXPECT_EQ(x, (std::vector<double>{1.5, 2.0, 2.5, 3.0}));
  EXPECT_TRUE(unionBreakpoints(both, 3.0, 3.0).empty());
}

}  // namespace
}  // namespace phosphor
