#pragma once
// Range checks for numbers read from a ParamSet, reported at the value's
// line: "key 'fov' must be in (0, 180), found 200" (the number printed by
// spectral/text.h formatNumber).

#include <limits>
#include <string>
#include <string_view>

#include "core/scene/params/param_set.h"

namespace phosphor {

struct Interval {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lowOpen = false, highOpen = false;

  bool contains(double v) const;
  // "positive", "not negative", "at least 1", "in (0, 180)".
  std::string describe() const;
};

inline constexpr Interval kPositive{0.0, std::numeric_limits<double>::infinity(), true, true};
inline constexpr Interval kNonNegative{0.0, std::numeric_limits<double>::infinity(), false, true};
inline constexpr Interval closedInterval(double lo, double hi) { return {lo, hi, false, false}; }
inline constexpr Interval openInterval(double lo, double hi) { return {lo, hi, true, true}; }
inline constexpr Interval atLeast(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), false, true};
}

double numberIn(const ParamValue& value, const Interval& allowed);
int intIn(const ParamValue& value, const Interval& allowed);
double getFloatIn(const ParamSet& params, std::string_view key, double fallback,
                  const Interval& allowed);
int getIntIn(const ParamSet& params, std::string_view key, int fallback, const Interval& allowed);

}  // namespace phosphor
