#pragma once
// A spectral quantity at the path's kLanes wavelengths (DESIGN.md §3): one
// value per lane, in double so that pdf ratios and throughputs stay accurate
// on long paths. Plain arithmetic, no allocation, no dispatch.

#include <array>
#include <cmath>

#include "spectral/wavelength_distribution.h"

namespace phosphor {

struct LaneSpectrum {
  std::array<double, kLanes> v{};

  LaneSpectrum() = default;
  explicit LaneSpectrum(double x) { v.fill(x); }

  double& operator[](int j) { return v[j]; }
  double operator[](int j) const { return v[j]; }

#define PHOSPHOR_LANE_OP(op)                                                       \
  LaneSpectrum& operator op##=(const LaneSpectrum& o) {                            \
    for (int j = 0; j < kLanes; ++j) v[j] op## = o.v[j];                           \
    return *this;                                                                  \
  }                                                                                \
  LaneSpectrum& operator op##=(double s) {                                         \
    for (int j = 0; j < kLanes; ++j) v[j] op## = s;                                \
    return *this;                                                                  \
  }                                                                                \
  friend LaneSpectrum operator op(LaneSpectrum a, const LaneSpectrum& b) { return a op## = b; } \
  friend LaneSpectrum operator op(LaneSpectrum a, double s) { return a op## = s; }
  PHOSPHOR_LANE_OP(+)
  PHOSPHOR_LANE_OP(-)
  PHOSPHOR_LANE_OP(*)
#undef PHOSPHOR_LANE_OP
  friend LaneSpectrum operator*(double s, LaneSpectrum a) { return a *= s; }

  // Lane-wise a / b with 0 where b == 0 (a lane with zero pdf contributes 0,
  // never NaN: DESIGN.md §3), for finite a. Written as arithmetic, a / b'
  // times a 0-or-1 mask with b' = 1 where b = 0, so that the loop
  // vectorises: a per-lane branch left scalar stores that the next
  // whole-spectrum load stalled on (about 1.5 % of a Cornell-box render's
  // time). Where b ≠ 0 the result is a / b exactly.
  friend LaneSpectrum safeDivide(const LaneSpectrum& a, const LaneSpectrum& b) {
    LaneSpectrum r;
    for (int j = 0; j < kLanes; ++j) {
      const double keep = b.v[j] == 0.0 ? 0.0 : 1.0;
      r.v[j] = a.v[j] / (b.v[j] + (1.0 - keep)) * keep;
    }
    return r;
  }

  double sum() const {
    double s = 0;
    for (double x : v) s += x;
    return s;
  }
  double max() const {
    double m = v[0];
    for (double x : v) m = x > m ? x : m;
    return m;
  }
  bool isZero() const {
    for (double x : v)
      if (x != 0.0) return false;
    return true;
  }
  bool isFinite() const {
    for (double x : v)
      if (!std::isfinite(x)) return false;
    return true;
  }
};

}  // namespace phosphor
