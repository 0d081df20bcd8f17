#include "srgb_basis.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace phosphor {

SrgbBasis::SrgbBasis(const SpectrumFile& file) {
  if (file.tables.size() != 3)
    throw std::invalid_argument("an RGB basis needs 3 columns (r, g, b), found " +
                                std::to_string(file.tables.size()));
  for (std::size_t k = 0; k < 3; ++k) columns_[k] = file.tables[k];
  std::span<const double> lambda = columns_[0].wavelengths();
  for (const SpectrumTable& c : columns_)
    if (c.size() != lambda.size() || !std::equal(lambda.begin(), lambda.end(), c.wavelengths().begin()))
      throw std::invalid_argument("the columns of an RGB basis must share their wavelengths");
  start_ = lambda.front();
  step_ = (lambda.back() - lambda.front()) / static_cast<double>(lambda.size() - 1);
  inverseStep_ = 1.0 / step_;
  rows_.resize(lambda.size());
  for (std::size_t i = 0; i < lambda.size(); ++i) {
    if (std::abs(lambda[i] - (start_ + static_cast<double>(i) * step_)) > 1e-9 * step_)
      throw std::invalid_argument("an RGB basis must be sampled uniformly");
    double sum = 0.0;
    for (std::size_t k = 0; k < 3; ++k) {
      double v = columns_[k].values()[i];
      if (!(v >= 0.0 && v <= 1.0))
        throw std::invalid_argument("an RGB basis value is outside [0, 1] at " +
                                    std::to_string(lambda[i]) + " nm");
      rows_[i][k] = v;
      sum += v;
    }
    if (std::abs(sum - 1.0) > 1e-9)
      throw std::invalid_argument("the RGB basis does not sum to 1 at " + std::to_string(lambda[i]) +
                                  " nm");
  }
}

SrgbBasis SrgbBasis::load(const SpectrumCatalog& catalog) {
  return SrgbBasis(catalog.loadFile(catalog.require("srgb-basis")));
}

Vector3d SrgbBasis::eval(double lambda) const {
  double x = (lambda - start_) * inverseStep_;
  double last = static_cast<double>(rows_.size() - 1);
  if (!(x >= 0.0 && x <= last)) return {0.0, 0.0, 0.0};
  std::size_t i = std::min(static_cast<std::size_t>(x), rows_.size() - 2);
  double u = x - static_cast<double>(i);
  const Vector3d& a = rows_[i];
  const Vector3d& b = rows_[i + 1];
  return {a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2])};
}

}  // namespace phosphor
