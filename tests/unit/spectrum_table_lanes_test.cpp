// The lanes' table lookups (spectral/spectrum_table_lanes.h) give, lane by
// lane, exactly SpectrumTable::eval, locate and value, in the vector code
// (AVX2, where the processor has it) and in the lane-by-lane code, on
// uniform and irregular grids, at and around every breakpoint, outside the
// table, and at NaN and infinities.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "spectral/cpu_features.h"
#include "spectral/spectrum_table_lanes.h"

namespace phosphor {
namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

SpectrumTable table(std::vector<double> lambda, std::uint32_t seed, const char* name) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(0.0, 2.0);
  std::vector<double> v(lambda.size());
  for (double& x : v) x = value(rng);
  return SpectrumTable(std::move(lambda), std::move(v), name);
}

std::vector<double> grid(double first, double step, int count) {
  std::vector<double> x;
  for (int i = 0; i < count; ++i) x.push_back(first + step * i);
  return x;
}

// Wavelengths that find every interval and its ends: each breakpoint and
// its neighbouring doubles, points between, the range's outside, and a
// random spread.
std::vector<double> probes(const SpectrumTable& t) {
  std::vector<double> l;
  const double inf = std::numeric_limits<double>::infinity();
  for (double x : t.wavelengths()) {
    l.push_back(x);
    l.push_back(std::nextafter(x, -inf));
    l.push_back(std::nextafter(x, inf));
  }
  auto w = t.wavelengths();
  for (std::size_t i = 0; i + 1 < w.size(); ++i) l.push_back(0.5 * (w[i] + w[i + 1]));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> spread(t.minLambda() - 20.0, t.maxLambda() + 20.0);
  for (int i = 0; i < 4000; ++i) l.push_back(spread(rng));
  l.insert(l.end(), {0.0, -1.0, 1e300, inf, -inf, std::numeric_limits<double>::quiet_NaN()});
  while (l.size() % kLanes) l.push_back(t.minLambda());
  return l;
}

std::vector<SpectrumTable> tables() {
  return {
      table(grid(360.0, 5.0, 95), 1, "uniform 5 nm"),
      // 0.1 is not a double: (λ − min) / step lands one interval off for
      // some λ, which the lookup must step back or forward from.
      table(grid(380.0, 0.1, 3001), 2, "uniform 0.1 nm"),
      table(grid(400.0, 4.0 / 3.0, 226), 3, "uniform 4/3 nm"),
      table({380.0, 781.0}, 4, "two samples"),
      table({300.0, 301.5, 310.0, 455.25, 455.5, 700.0, 830.0}, 5, "irregular"),
  };
}

class SpectrumTableLanes : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override { setLaneLookupsScalarOnly(GetParam()); }
  void TearDown() override { setLaneLookupsScalarOnly(false); }
};

TEST_P(SpectrumTableLanes, EvalIsEachLanesEval) {
  for (const SpectrumTable& t : tables()) {
    if (t.name().rfind("uniform", 0) == 0) {
      EXPECT_TRUE(t.uniformGrid()) << t.name();
    }
    std::vector<double> l = probes(t);
    for (std::size_t f = 0; f < l.size(); f += kLanes) {
      std::array<double, kLanes> lambda, out;
      for (int j = 0; j < kLanes; ++j) lambda[j] = l[f + j];
      evalLanes(t, lambda, out);
      for (int j = 0; j < kLanes; ++j)
        ASSERT_TRUE(sameBits(out[j], t.eval(lambda[j])))
            << t.name() << " at " << lambda[j] << ": " << out[j] << " against " << t.eval(lambda[j]);
    }
  }
}

TEST_P(SpectrumTableLanes, LocateIsEachLanesLocateAndValueReadsAnyTableOnTheGrid) {
  for (const SpectrumTable& t : tables()) {
    const SpectrumTable other = table(std::vector<double>(t.wavelengths().begin(), t.wavelengths().end()), 99, "same grid");
    std::vector<double> l = probes(t);
    std::mt19937 rng(11);
    for (std::size_t f = 0; f < l.size(); f += kLanes) {
      std::array<double, kLanes> lambda, value;
      std::array<bool, kLanes> live;
      for (int j = 0; j < kLanes; ++j) lambda[j] = l[f + j], live[j] = rng() % 4 != 0;
      LanePositions at;
      at.i.fill(12345);  // stale positions must be overwritten
      locateLanes(t, lambda, live, at);
      valueLanes(other, at, value);
      for (int j = 0; j < kLanes; ++j) {
        const SpectrumTable::Position p = live[j] ? t.locate(lambda[j]) : SpectrumTable::Position{};
        ASSERT_EQ(at.i[j], static_cast<std::int64_t>(p.i)) << t.name() << " at " << lambda[j];
        ASSERT_TRUE(sameBits(at.t[j], p.t)) << t.name() << " at " << lambda[j];
        ASSERT_TRUE(sameBits(value[j], other.value(p))) << t.name() << " at " << lambda[j];
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Code, SpectrumTableLanes, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& p) { return p.param ? "LaneByLane" : "Vectorised"; });

// The default build on an AVX2 processor takes the vector code, so the
// tests above compare it with the scalar lookups.
TEST(SpectrumTableLanes, FourLanesOnAvx2AreVectorised) {
#if defined(__x86_64__)
  if (kLanes == 4 && cpuHasAvx2()) EXPECT_TRUE(laneLookupsVectorised());
  else EXPECT_FALSE(laneLookupsVectorised());
#else
  EXPECT_FALSE(laneLookupsVectorised());
#endif
}

}  // namespace
}  // namespace phosphor
