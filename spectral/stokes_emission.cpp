#include "stokes_emission.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "spectrum_integral.h"

namespace phosphor {
namespace {

// ∫_x0^x1 e(λ) λ dλ for e linear on [x0, x1]: Simpson's rule, exact for the
// quadratic e(λ) λ.
double integrateWeighted(const SpectrumTable& e, double x0, double x1) {
  if (!(x1 > x0)) return 0.0;
  double m = 0.5 * (x0 + x1);
  double e0 = e.eval(x0), e1 = e.eval(x1), em = e.eval(m);  // e is continuous on its support
  return (x1 - x0) / 6.0 * (e0 * x0 + 4.0 * em * m + e1 * x1);
}

}  // namespace

StokesEmission::StokesEmission(SpectrumTable excitation, SpectrumTable emission, double quantumYield)
    : excitation_(std::move(excitation)), emission_(std::move(emission)), q_(quantumYield) {
  if (!(q_ >= 0.0 && q_ <= 1.0)) throw std::invalid_argument("quantum_yield must be in [0, 1]");
  if (excitation_.empty() || emission_.empty()) throw std::invalid_argument("fluorescence needs two tables");
  if (excitation_.minValue() < 0.0 || excitation_.maxValue() > 1.0)
    throw std::invalid_argument("excitation must be in [0, 1]");
  if (emission_.minValue() < 0.0) throw std::invalid_argument("emission cannot be negative");
  auto x = emission_.wavelengths();
  auto v = emission_.values();
  const std::size_t n = x.size();
  tail_.assign(n, 0.0);
  for (std::size_t i = n - 1; i-- > 0;) tail_[i] = tail_[i + 1] + integrateWeighted(emission_, x[i], x[i + 1]);
  if (!(tail_[0] > 0.0) || !std::isfinite(tail_[0]))
    throw std::invalid_argument("emission has no positive finite power (its ∫ e(λ) λ dλ is " +
                                std::to_string(tail_[0]) + ")");
  std::size_t last = n - 1;
  while (last > 0 && !(v[last] > 0.0) && !(v[last - 1] > 0.0)) --last;
  excitationLimit_ = x[last];
}

double StokesEmission::normalisation(double mu) const {
  auto x = emission_.wavelengths();
  if (!(mu > x.front())) return tail_[0];
  if (!(mu < x.back())) return 0.0;
  // The row after μ, then the part of μ's interval above μ.
  std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), mu) - x.begin());
  return tail_[i] + integrateWeighted(emission_, mu, x[i]);
}

double StokesEmission::excitationFactor(double mu) const {
  double a = excitation_.eval(mu);
  if (!(a > 0.0) || !(mu < excitationLimit_)) return 0.0;
  double n = normalisation(mu);
  return n > 0.0 ? q_ * a * mu / n : 0.0;
}

double StokesEmission::kappa(double mu, double lambda) const {
  if (!(mu < lambda)) return 0.0;
  return excitationFactor(mu) * emission_.eval(lambda);
}

std::optional<double> firstWavelengthAboveOne(const SpectrumTable& reflectance, const SpectrumTable& excitation) {
  const SpectrumTable* tables[] = {&reflectance, &excitation};
  double lo = std::min(reflectance.minLambda(), excitation.minLambda());
  double hi = std::max(reflectance.maxLambda(), excitation.maxLambda());
  for (double l : unionBreakpoints(tables, lo, hi))
    if (reflectance.eval(l) + excitation.eval(l) > 1.0) return l;
  return std::nullopt;
}

}  // namespace phosphor
