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
  double step = (lambda_.back() - lambda_.front()) / double(lambda_.size() - 1);
  // Uniform if every row is within 1e-9 of its wavelength of the uniform
  // grid, and within a quarter step: locate() corrects its O(1) estimate
  // by at most one row, which a finer grid (0.1 pm) could exceed.
  uniform_ = true;
  for (std::size_t i = 0; i < lambda_.size() && uniform_; ++i)
    uniform_ = std::abs(lambda_[i] - (lambda_.front() + double(i) * step)) <= std::min(1e-9 * lambda_[i], 0.25 * step);
  inverseStep_ = 1.0 / step;
  minLambdaOrNaN_ = lambda_.front();
  maxLambdaOrNaN_ = lambda_.back();
}

SpectrumTable SpectrumTable::constant(double value, double lo, double hi, std::string name) {
  return SpectrumTable({lo, hi}, {value, value}, std::move(name));
}

double SpectrumTable::maxValue() const { return *std::max_element(value_.begin(), value_.end()); }
double SpectrumTable::minValue() const { return *std::min_element(value_.begin(), value_.end()); }

SpectrumTable SpectrumTable::scaled(double factor) const {
  SpectrumTable out = *this;
  for (double& v : out.value_) v *= factor;
  return out;
}

}  // namespace phosphor
