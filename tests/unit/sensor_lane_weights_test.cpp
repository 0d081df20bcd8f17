// SensorLaneWeights (integrators/spectral_estimate.h): w_c(λ_j) =
// exposure · K · k_c · s_c(λ_j) / p(λ_j), and exactly 0 where p(λ_j) = 0,
// checked against the response tables' own samples interpolated by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "integrators/spectral_estimate.h"

namespace phosphor {
namespace {

SensorChannel channel(const char* name, std::vector<double> lambda, std::vector<double> value, double scale) {
  SensorChannel c;
  c.name = name;
  c.response = SpectrumTable(std::move(lambda), std::move(value), name);
  c.integral = 1.0;
  c.scale = scale;
  return c;
}

// Lane 0 and 2 inside every table, lane 1 with zero pdf, lane 3 outside the tables.
WavelengthSample lanes() {
  static_assert(kLanes == 4, "the lanes below are written for four");
  return {{450.0, 500.0, 620.0, 720.0}, {0.004, 0.0, 0.0025, 0.001}};
}

void expectWeights(const Sensor& sensor, double exposure, const double (&expected)[2][4]) {
  auto w = std::make_unique<SensorLaneWeights>();
  w->weight[0] = w->weight[1] = LaneSpectrum(std::numeric_limits<double>::quiet_NaN());  // stale values
  w->set(sensor, lanes(), exposure);
  ASSERT_EQ(w->channels, 2u);
  for (int c = 0; c < 2; ++c)
    for (int j = 0; j < kLanes; ++j) EXPECT_DOUBLE_EQ(w->weight[c][j], expected[c][j]) << "channel " << c << " lane " << j;
}

TEST(SensorLaneWeights, ChannelsOnOneGridShareTheirIntervalSearch) {
  Sensor sensor("shared", {channel("a", {400, 500, 700}, {0, 2, 1}, 1.0), channel("b", {400, 500, 700}, {4, 1, 0}, 3.0)});
  ASSERT_TRUE(sensor.sharedGrid());
  sensor.setUnits(2.0, "test");
  // s_a(450) = 1, s_a(620) = 2 − 0.6 = 1.4; s_b(450) = 2.5, s_b(620) = 0.4.
  const double e = 0.5 * 2.0;
  const double expected[2][4] = {{e * 1.0 / 0.004, 0.0, e * 1.4 / 0.0025, 0.0},
                                 {e * 3.0 * 2.5 / 0.004, 0.0, e * 3.0 * 0.4 / 0.0025, 0.0}};
  expectWeights(sensor, 0.5, expected);
}

TEST(SensorLaneWeights, ChannelsOnTheirOwnGridsLookUpEach) {
  Sensor sensor("own", {channel("a", {400, 500, 700}, {0, 2, 1}, 1.0), channel("b", {420, 520, 680}, {1, 3, 1}, 1.0)});
  ASSERT_FALSE(sensor.sharedGrid());
  // s_b(450) = 1 + 2 · 0.3 = 1.6, s_b(620) = 3 − 2 · 100/160 = 1.75.
  const double expected[2][4] = {{1.0 / 0.004, 0.0, 1.4 / 0.0025, 0.0}, {1.6 / 0.004, 0.0, 1.75 / 0.0025, 0.0}};
  expectWeights(sensor, 1.0, expected);
}

}  // namespace
}  // namespace phosphor
