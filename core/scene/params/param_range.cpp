#include "core/scene/params/param_range.h"

#include <cmath>

#include "spectral/text.h"

namespace phosphor {

bool Interval::contains(double v) const {
  bool aboveLo = lowOpen ? v > lo : v >= lo;
  bool belowHi = highOpen ? v < hi : v <= hi;
  return aboveLo && belowHi;
}

std::string Interval::describe() const {
  if (std::isinf(hi)) {
    if (lo == 0.0) return lowOpen ? "positive" : "zero or positive";
    return (lowOpen ? "greater than " : "at least ") + formatNumber(lo);
  }
  return "in " + std::string(lowOpen ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
         (highOpen ? ")" : "]");
}

double numberIn(const ParamValue& value, const Interval& allowed) {
  double v = value.asNumber();
  if (!allowed.contains(v))
    value.fail(value.label() + " must be " + allowed.describe() + ", found " + formatNumber(v));
  return v;
}

int intIn(const ParamValue& value, const Interval& allowed) {
  int v = value.asInt();
  if (!allowed.contains(v))
    value.fail(value.label() + " must be " + allowed.describe() + ", found " + formatNumber(v));
  return v;
}

double getFloatIn(const ParamSet& params, std::string_view key, double fallback,
                  const Interval& allowed) {
  std::optional<ParamValue> v = params.find(key);
  return v ? numberIn(*v, allowed) : fallback;
}

int getIntIn(const ParamSet& params, std::string_view key, int fallback, const Interval& allowed) {
  std::optional<ParamValue> v = params.find(key);
  return v ? intIn(*v, allowed) : fallback;
}

}  // namespace phosphor
