#pragma once
// The pdfs a wavelength sampler can draw from (DESIGN.md §2), behind one
// value type: uniform (hero wavelength sampling), the fixed "visible" pdf of
// mainstream renderers, and a tabulated pdf built from the scene's own tables
// (continuous MIS). One call per camera path draws the whole lane tuple, so the
// per-lane code never dispatches.

#include <array>
#include <variant>

#include "piecewise_quadratic_distribution.h"

namespace phosphor {

// Wavelengths carried by one path; lane 0 is the hero. Set by the CMake
// option PHOSPHOR_LANES; 1 makes a monochromatic path tracer (one wavelength
// per path), the baseline for what the extra lanes cost.
#ifndef PHOSPHOR_LANES
#define PHOSPHOR_LANES 4
#endif
inline constexpr int kLanes = PHOSPHOR_LANES;
static_assert(kLanes >= 1, "PHOSPHOR_LANES must be at least 1");

struct WavelengthSample {
  std::array<double, kLanes> lambda;
  std::array<double, kLanes> pdf;  // marginal density of each lane, 1/nm
};

// p(λ) = 1/(hi - lo) on [lo, hi].
class UniformWavelengths {
 public:
  UniformWavelengths(double lo, double hi);
  double sample(double u) const { return lo_ + u * (hi_ - lo_); }
  double pdf(double lambda) const { return lambda >= lo_ && lambda <= hi_ ? 1.0 / (hi_ - lo_) : 0.0; }
  double cdf(double lambda) const;
  double minValue() const { return lo_; }
  double maxValue() const { return hi_; }

 private:
  double lo_, hi_;
};

// p(λ) ∝ 1/cosh²(0.0072 (λ − 538)) on [360, 830]: the scene-independent pdf
// shaped like the CIE 1931 response that mainstream spectral renderers use.
// Its CDF is a tanh, so sampling inverts in closed form.
class VisibleWavelengths {
 public:
  static constexpr double kScale = 0.0072, kCentre = 538.0;
  VisibleWavelengths(double lo = 360.0, double hi = 830.0);
  double sample(double u) const;
  double pdf(double lambda) const;
  double cdf(double lambda) const;
  double minValue() const { return lo_; }
  double maxValue() const { return hi_; }

 private:
  double lo_, hi_, tanhLo_, tanhHi_;
};

class WavelengthDistribution {
 public:
  using Variant = std::variant<UniformWavelengths, VisibleWavelengths, PiecewiseQuadraticDistribution>;
  explicit WavelengthDistribution(Variant v) : v_(std::move(v)) {}

  double sample(double u) const { return std::visit([u](const auto& d) { return d.sample(u); }, v_); }
  double pdf(double lambda) const {
    return std::visit([lambda](const auto& d) { return d.pdf(lambda); }, v_);
  }
  double cdf(double lambda) const {
    return std::visit([lambda](const auto& d) { return d.cdf(lambda); }, v_);
  }
  double minValue() const { return std::visit([](const auto& d) { return d.minValue(); }, v_); }
  double maxValue() const { return std::visit([](const auto& d) { return d.maxValue(); }, v_); }

  // The stratified rotation of DESIGN.md §2: λ_j = P⁻¹((u + j/n) mod 1).
  // Each lane has marginal density p and the hero is a uniformly random
  // member of the tuple, which is what the SMIS estimator needs.
  WavelengthSample sampleTuple(double u) const;
  // The lanes' u values of that rotation, (u + j/n) mod 1.
  static std::array<double, kLanes> laneValues(double u);

  const Variant& variant() const { return v_; }

 private:
  Variant v_;
};

}  // namespace phosphor
