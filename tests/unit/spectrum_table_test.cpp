#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "spectral/spectrum_table.h"

namespace phosphor {
namespace {

SpectrumTable ramp() { return SpectrumTable({400, 500, 700}, {1, 3, 0}, "ramp"); }

TEST(SpectrumTable, InterpolatesLinearlyBetweenItsOwnSamples) {
  SpectrumTable t = ramp();
  EXPECT_DOUBLE_EQ(t.eval(400), 1.0);
  EXPECT_DOUBLE_EQ(t.eval(450), 2.0);
  EXPECT_DOUBLE_EQ(t.eval(500), 3.0);
  EXPECT_DOUBLE_EQ(t.eval(650), 0.75);
  EXPECT_DOUBLE_EQ(t.eval(700), 0.0);
}

TEST(SpectrumTable, IsZeroOutsideItsRange) {
  SpectrumTable t = ramp();
  EXPECT_EQ(t.eval(399.999), 0.0);
  EXPECT_EQ(t.eval(700.001), 0.0);
  EXPECT_EQ(t.eval(std::numeric_limits<double>::quiet_NaN()), 0.0);
  EXPECT_EQ(SpectrumTable().eval(500), 0.0);
}

TEST(SpectrumTable, RejectsInvalidTablesBuiltInCode) {
  EXPECT_THROW(SpectrumTable({400}, {1}, "one"), std::invalid_argument);
  EXPECT_THROW(SpectrumTable({400, 400}, {1, 1}, "dup"), std::invalid_argument);
  EXPECT_THROW(SpectrumTable({500, 400}, {1, 1}, "desc"), std::invalid_argument);
  EXPECT_THROW(SpectrumTable({400, 500}, {1}, "count"), std::invalid_argument);
  EXPECT_THROW(SpectrumTable({400, 500}, {1, std::nan("")}, "nan"), std::invalid_argument);
  EXPECT_THROW(SpectrumTable({-1, 500}, {1, 1}, "negative nm"), std::invalid_argument);
}

TEST(SpectrumTable, ReportsRangeAndScales) {
  SpectrumTable t = ramp().scaled(2.0);
  EXPECT_EQ(t.minLambda(), 400);
  EXPECT_EQ(t.maxLambda(), 700);
  EXPECT_EQ(t.maxValue(), 6.0);
  EXPECT_EQ(t.minValue(), 0.0);
  EXPECT_DOUBLE_EQ(t.eval(450), 4.0);
}

// A grid so fine (0.1 pm) that the uniform test's tolerance, 1e-9 of the
// wavelength, spans several rows: rows that drift by up to four steps from
// a uniform grid while still increasing. The O(1) lookup steps at most one
// row from its estimate, so such a table must be searched, and each
// evaluation interpolate its own two rows.
TEST(SpectrumTable, GridsFinerThanTheUniformToleranceAreSearched) {
  std::vector<double> l, v;
  const double step = 1e-7;
  for (int i = 0; i < 200; ++i) {
    l.push_back(500.0 + i * step + 4.0 * step * std::sin(M_PI * i / 199.0));
    v.push_back(i % 2);
  }
  const SpectrumTable t(l, v, "fine");
  EXPECT_FALSE(t.uniformGrid());
  for (int k = 0; k <= 10000; ++k) {
    const double x = l.front() + (l.back() - l.front()) * (k / 10000.0);
    const std::size_t i = std::min<std::size_t>(std::upper_bound(l.begin(), l.end(), x) - l.begin(), l.size() - 1);
    const double expected = v[i - 1] + (x - l[i - 1]) / (l[i] - l[i - 1]) * (v[i] - v[i - 1]);
    ASSERT_EQ(t.eval(x), expected) << "at " << x;
  }
}

}  // namespace
}  // namespace phosphor

namespace phosphor {
namespace {

TEST(SpectrumTable, UniformAndIrregularTablesEvaluateAlike) {
  // The same 1 nm samples, once as they are (uniform: O(1) lookup) and once
  // with one extra breakpoint on a line between two rows (binary search):
  // every evaluation must agree to the last bit where the functions agree.
  std::vector<double> l, v;
  for (int i = 0; i <= 470; ++i) {
    l.push_back(360.0 + i);
    v.push_back(std::sin(0.1 * i) + 1.5);
  }
  SpectrumTable uniform(l, v, "uniform");
  std::vector<double> l2 = l, v2 = v;
  l2.insert(l2.begin() + 1, 360.5);
  v2.insert(v2.begin() + 1, 0.5 * (v[0] + v[1]));
  SpectrumTable irregular(l2, v2, "irregular");
  for (double x = 361.0; x <= 830.0; x += 0.0137)
    ASSERT_EQ(uniform.eval(x), irregular.eval(x)) << x;
  for (double x : l) ASSERT_EQ(uniform.eval(x), irregular.eval(x)) << x;  // exactly at the rows
  EXPECT_EQ(uniform.eval(830.0), v.back());
  EXPECT_EQ(uniform.eval(std::nextafter(830.0, 900.0)), 0.0);
}

}  // namespace
}  // namespace phosphor
