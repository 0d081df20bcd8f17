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
  uniform_ = true;
  for (std::size_t i = 0; i < lambda_.size() && uniform_; ++i)
    uniform_ = std::abs(lambda_[i] - (lambda_.front() + double(i) * step)) <= 1e-9 * lambda_[i];
  inverseStep_ = 1.0 / step;
}

SpectrumTable SpectrumTable::constant(double value, double lo, double hi, std::string name) {
  return SpectrumTable({lo, hi}, {value, value}, std::move(name));
}

double SpectrumTable::eval(double lambda) const { return value(locate(lambda)); }

SpectrumTable::Position SpectrumTable::locate(double lambda) const {
  if (lambda_.empty()) return {};
  if (!(lambda >= lambda_.front() && lambda <= lambda_.back())) return {};  // also NaN
  std::size_t last = lambda_.size() - 1, i;  // interval [i - 1, i]
  if (uniform_) {
    i = std::min<std::size_t>(static_cast<std::size_t>((lambda - lambda_.front()) * inverseStep_) + 1, last);
    // Rounding can land one interval off; step back or forward to the one
    // binary search would find (the first sample strictly greater).
    if (i > 1 && lambda < lambda_[i - 1]) --i;
    else if (i < last && lambda >= lambda_[i]) ++i;
  } else {
    auto it = std::upper_bound(lambda_.begin(), lambda_.end(), lambda);
    i = std::min<std::size_t>(it - lambda_.begin(), last);
  }
  double x0 = lambda_[i - 1], x1 = lambda_[i];
  return {i, (lambda - x0) / (x1 - x0)};
}

double SpectrumTable::maxValue() const { return *std::max_element(value_.begin(), value_.end()); }
double SpectrumTable::minValue() const { return *std::min_element(value_.begin(), value_.end()); }

SpectrumTable SpectrumTable::scaled(double factor) const {
  SpectrumTable out = *this;
  for (double& v : out.value_) v *= factor;
  return out;
}

}  // namespace phosphor
