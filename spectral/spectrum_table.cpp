#include "spectrum_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phosphor {

SpectrumTable::SpectrumTable(std::vector<double> lambda, std::vector<double> value,
                             std::string name)
    : lambda_(std::move(lambda)), value_(std::move(value)), name_(std::move(name)) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument("spectrum '" + name_ + "': " + what);
  };
  if (lambda_.size() != value_.size()) fail("wavelength and value counts differ");
  if (lambda_.size() < 2) fail("needs at least two samples");
  for (std::size_t i = 0; i < lambda_.size(); ++i) {
    if (!std::isfinite(lambda_[i]) || lambda_[i] <= 0.0) fail("wavelength not finite and positive");
    if (!std::isfinite(value_[i])) fail("value not finite");
    if (i > 0 && !(lambda_[i] > lambda_[i - 1])) fail("wavelengths not strictly increasing");
  }
}

SpectrumTable SpectrumTable::constant(double value, double lo, double hi, std::string name) {
  return SpectrumTable({lo, hi}, {value, value}, std::move(name));
}

double SpectrumTable::eval(double lambda) const {
  if (lambda_.empty()) return 0.0;
  if (!(lambda >= lambda_.front() && lambda <= lambda_.back())) return 0.0;  // also NaN
  // First sample strictly greater than lambda; clamp so the last sample is inside.
  auto it = std::upper_bound(lambda_.begin(), lambda_.end(), lambda);
  std::size_t i = std::min<std::size_t>(it - lambda_.begin(), lambda_.size() - 1);
  double x0 = lambda_[i - 1], x1 = lambda_[i];
  double t = (lambda - x0) / (x1 - x0);
  return value_[i - 1] + t * (value_[i] - value_[i - 1]);
}

double SpectrumTable::maxValue() const { return *std::max_element(value_.begin(), value_.end()); }
double SpectrumTable::minValue() const { return *std::min_element(value_.begin(), value_.end()); }

SpectrumTable SpectrumTable::scaled(double factor) const {
  SpectrumTable out = *this;
  for (double& v : out.value_) v *= factor;
  return out;
}

}  // namespace phosphor
