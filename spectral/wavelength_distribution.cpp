#include "wavelength_distribution.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phosphor {

UniformWavelengths::UniformWavelengths(double lo, double hi) : lo_(lo), hi_(hi) {
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi))
    throw std::invalid_argument("uniform wavelengths need a finite range lo < hi");
}

double UniformWavelengths::cdf(double lambda) const {
  return std::clamp((lambda - lo_) / (hi_ - lo_), 0.0, 1.0);
}

VisibleWavelengths::VisibleWavelengths(double lo, double hi)
    : lo_(lo), hi_(hi),
      tanhLo_(std::tanh(kScale * (lo - kCentre))),
      tanhHi_(std::tanh(kScale * (hi - kCentre))) {
  if (!(lo < hi)) throw std::invalid_argument("visible wavelengths need lo < hi");
}

double VisibleWavelengths::sample(double u) const {
  double lambda = kCentre + std::atanh(tanhLo_ + u * (tanhHi_ - tanhLo_)) / kScale;
  return std::clamp(lambda, lo_, hi_);
}

double VisibleWavelengths::pdf(double lambda) const {
  if (!(lambda >= lo_ && lambda <= hi_)) return 0.0;
  double c = std::cosh(kScale * (lambda - kCentre));
  return kScale / (c * c * (tanhHi_ - tanhLo_));
}

double VisibleWavelengths::cdf(double lambda) const {
  if (!(lambda > lo_)) return 0.0;
  if (lambda >= hi_) return 1.0;
  return (std::tanh(kScale * (lambda - kCentre)) - tanhLo_) / (tanhHi_ - tanhLo_);
}

std::array<double, kLanes> WavelengthDistribution::laneValues(double u) {
  std::array<double, kLanes> uj;
  for (int j = 0; j < kLanes; ++j) {
    uj[j] = u + static_cast<double>(j) / kLanes;
    if (uj[j] >= 1.0) uj[j] -= 1.0;
  }
  return uj;
}

WavelengthSample WavelengthDistribution::sampleTuple(double u) const {
  // One dispatch per path, not per lane.
  return std::visit(
      [u](const auto& d) {
        const std::array<double, kLanes> uj = laneValues(u);
        WavelengthSample s;
        if constexpr (requires { d.sampleWithPdf(uj[0]); }) {
          std::array<PiecewiseQuadraticDistribution::Sample, kLanes> lanes;
          d.sampleWithPdf(uj, lanes);  // the lanes' inversions interleaved
          for (int j = 0; j < kLanes; ++j) s.lambda[j] = lanes[j].x, s.pdf[j] = lanes[j].pdf;
        } else {
          for (int j = 0; j < kLanes; ++j) {
            s.lambda[j] = d.sample(uj[j]);
            s.pdf[j] = d.pdf(s.lambda[j]);
          }
        }
        return s;
      },
      v_);
}

}  // namespace phosphor
