// The t threshold of validation/seed_statistics.h against Student's tables.

#include <gtest/gtest.h>

#include "validation/seed_statistics.h"

namespace phosphor::validation {
namespace {

TEST(SeedStatistics, StudentTCriticalValuesMatchTheTables) {
  // Two-sided critical values (e.g. Abramowitz & Stegun, Table 26.10).
  EXPECT_NEAR(studentTCritical(15, 0.05), 2.131, 1e-3);
  EXPECT_NEAR(studentTCritical(7, 0.01), 3.499, 1e-3);
  EXPECT_NEAR(studentTCritical(31, 0.001), 3.633, 1e-3);
  // Many degrees of freedom: the normal's 4 σ (6.3e-5 two-sided).
  EXPECT_NEAR(studentTCritical(100000, 6.334e-5), 4.0, 1e-3);
}

}  // namespace
}  // namespace phosphor::validation
