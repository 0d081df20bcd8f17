#include "chi_square.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace phosphor::test {
namespace {

// Series for P(a, x), good for x < a + 1.
double lowerGammaSeries(double a, double x) {
  double term = 1.0 / a, sum = term;
  for (int n = 1; n < 10000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * 1e-16) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Continued fraction for Q(a, x) (modified Lentz), good for x >= a + 1.
double upperGammaFraction(double a, double x) {
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-16) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

}  // namespace

double chiSquareSurvival(double x, int k) {
  if (k <= 0) throw std::invalid_argument("chi-square needs positive degrees of freedom");
  if (x <= 0.0) return 1.0;
  double a = 0.5 * k, half = 0.5 * x;
  return half < a + 1.0 ? 1.0 - lowerGammaSeries(a, half) : upperGammaFraction(a, half);
}

ChiSquareResult chiSquareTest(std::span<const double> observed, std::span<const double> expected,
                              double minExpected) {
  if (observed.size() != expected.size() || observed.empty())
    throw std::invalid_argument("chiSquareTest: observed and expected differ in size");
  ChiSquareResult r;
  std::vector<double> obs, exp;
  double o = 0.0, e = 0.0;
  for (std::size_t i = 0; i < observed.size(); ++i) {
    if (expected[i] <= 0.0) r.impossibleSamples += observed[i];
    o += observed[i];
    e += expected[i];
    if (e >= minExpected) {
      obs.push_back(o);
      exp.push_back(e);
      o = e = 0.0;
    }
  }
  if (!obs.empty()) {  // leftovers join the last bin
    obs.back() += o;
    exp.back() += e;
  }
  for (std::size_t i = 0; i < obs.size(); ++i) {
    double diff = obs[i] - exp[i];
    r.statistic += diff * diff / exp[i];
  }
  r.degreesOfFreedom = static_cast<int>(obs.size()) - 1;
  r.pValue = r.degreesOfFreedom > 0 ? chiSquareSurvival(r.statistic, r.degreesOfFreedom) : 1.0;
  if (r.impossibleSamples > 0.0) r.pValue = 0.0;
  return r;
}

std::string ChiSquareResult::describe() const {
  std::ostringstream s;
  s << "chi2 = " << statistic << " with " << degreesOfFreedom << " dof, p = " << pValue
    << " (alpha " << kChiSquareAlpha << "), samples where none are expected: " << impossibleSamples;
  return s.str();
}

double TestRng::uniform() {
  unsigned long long z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

}  // namespace phosphor::test
