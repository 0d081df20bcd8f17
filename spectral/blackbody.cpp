#include "blackbody.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace phosphor {
namespace {

constexpr double kTableStart = 360.0, kTableEnd = 830.0, kTableStep = 0.5;

// log of B_λ in W·m⁻²·sr⁻¹·nm⁻¹, stable for any exponent.
double logPlanck(double lambdaNm, double kelvin) {
  double lambda = lambdaNm * 1e-9;  // m
  double x = kPlanckConstant * kSpeedOfLight / (lambda * kBoltzmannConstant * kelvin);
  // log(e^x − 1) = x + log(1 − e^−x), which stays finite where e^x overflows.
  double logExpm1 = x > 30.0 ? x + std::log1p(-std::exp(-x)) : std::log(std::expm1(x));
  double log2hc2 = std::log(2.0 * kPlanckConstant * kSpeedOfLight * kSpeedOfLight);
  return log2hc2 - 5.0 * std::log(lambda) - logExpm1 + std::log(1e-9);  // per nm
}

}  // namespace

double planckRadiance(double lambdaNm, double kelvin) {
  return std::exp(logPlanck(lambdaNm, kelvin));
}

SpectrumTable blackbodySpectrum(double kelvin) {
  if (!(std::isfinite(kelvin) && kelvin > 0.0))
    throw std::invalid_argument("blackbody temperature must be finite and positive");
  int n = static_cast<int>(std::lround((kTableEnd - kTableStart) / kTableStep)) + 1;
  std::vector<double> lambda(n), logValue(n), value(n);
  for (int i = 0; i < n; ++i) {
    lambda[i] = kTableStart + kTableStep * i;
    logValue[i] = logPlanck(lambda[i], kelvin);
  }
  double peak = *std::max_element(logValue.begin(), logValue.end());
  for (int i = 0; i < n; ++i) value[i] = std::exp(logValue[i] - peak);
  std::ostringstream name;
  name << "blackbody " << kelvin << " K";
  return SpectrumTable(std::move(lambda), std::move(value), name.str());
}

}  // namespace phosphor
