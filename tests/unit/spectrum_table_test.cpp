#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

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

}  // namespace
}  // namespace phosphor
