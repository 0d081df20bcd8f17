#pragma once
// The shared z-test for Monte Carlo estimator means: accumulate the samples
// of an estimator, then ask how many standard errors its mean lies from a
// reference value (or from another estimate). Tests state their threshold;
// 4 standard errors is a two-sided false-alarm rate of 6e-5 per comparison
// for a normal mean.

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace phosphor::test {

// Welford's running mean and variance.
class MeanEstimate {
 public:
  void add(double x) {
    ++n_;
    double d = x - mean_;
    mean_ += d / n_;
    m2_ += d * (x - mean_);
  }
  long long count() const { return n_; }
  double mean() const { return mean_; }
  double variance() const { return n_ > 1 ? m2_ / (n_ - 1) : 0.0; }
  double standardError() const { return n_ > 0 ? std::sqrt(variance() / n_) : 0.0; }

 private:
  long long n_ = 0;
  double mean_ = 0.0, m2_ = 0.0;
};

inline constexpr double kZTestSigmas = 4.0;

// (mean − reference) / SE; ±∞ for a zero-variance estimate that differs.
inline double zScore(const MeanEstimate& e, double reference) {
  double d = e.mean() - reference, se = e.standardError();
  if (se == 0.0) return d == 0.0 ? 0.0 : std::copysign(INFINITY, d);
  return d / se;
}

// z of the difference of two independent estimates.
inline double zScore(const MeanEstimate& a, const MeanEstimate& b) {
  double d = a.mean() - b.mean();
  double se = std::hypot(a.standardError(), b.standardError());
  if (se == 0.0) return d == 0.0 ? 0.0 : std::copysign(INFINITY, d);
  return d / se;
}

// The estimate of a batch of independent samples (for example one per pixel).
inline MeanEstimate meanOf(const std::vector<double>& samples) {
  MeanEstimate e;
  for (double s : samples) e.add(s);
  return e;
}

inline std::string describe(const MeanEstimate& e, double reference) {
  std::ostringstream s;
  s << "mean " << e.mean() << " ± " << e.standardError() << " (n = " << e.count() << "), reference "
    << reference << ", z = " << zScore(e, reference);
  return s.str();
}

}  // namespace phosphor::test
