#include "spectrum_integral.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace phosphor {

std::vector<double> unionBreakpoints(std::span<const SpectrumTable* const> tables, double lo,
                                     double hi) {
  std::vector<double> x;
  if (!(lo < hi)) return x;
  x.push_back(lo);
  x.push_back(hi);
  for (const SpectrumTable* t : tables)
    for (double l : t->wavelengths())
      if (l > lo && l < hi) x.push_back(l);
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
  return x;
}

double integrateProduct(std::span<const SpectrumTable* const> factors) {
  if (factors.empty() || factors.size() > kMaxExactFactors)
    throw std::invalid_argument("integrateProduct: between 1 and 5 factors are exact");
  // The product vanishes outside the intersection of the supports.
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  for (const SpectrumTable* t : factors) {
    if (t->empty()) return 0.0;
    lo = std::max(lo, t->minLambda());
    hi = std::min(hi, t->maxLambda());
  }
  std::vector<double> x = unionBreakpoints(factors, lo, hi);

  // Gauss-Legendre, 3 nodes on [-1, 1]: ±sqrt(3/5) with weight 5/9, 0 with 8/9.
  static const double kNode = std::sqrt(0.6);
  static constexpr double kWeightOuter = 5.0 / 9.0, kWeightCentre = 8.0 / 9.0;
  auto product = [&](double lambda) {
    double p = 1.0;
    for (const SpectrumTable* t : factors) p *= t->eval(lambda);
    return p;
  };
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    double half = 0.5 * (x[i + 1] - x[i]), mid = 0.5 * (x[i + 1] + x[i]);
    sum += half * (kWeightOuter * product(mid - half * kNode) + kWeightCentre * product(mid) +
                   kWeightOuter * product(mid + half * kNode));
  }
  return sum;
}

double integrateProduct(std::initializer_list<const SpectrumTable*> factors) {
  return integrateProduct(std::span<const SpectrumTable* const>(factors.begin(), factors.size()));
}

}  // namespace phosphor
