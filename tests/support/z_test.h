#pragma once
// The one z-test helper for estimator means. A test collects independent
// estimates (for example one per pixel of a uniformly lit image), and
// compares their mean with a reference in standard errors of the mean. The
// threshold is stated by the caller; kZThreshold is the suite's default.

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace phosphor::test {

// |z| < 4.5 has a two-sided false-alarm probability of 7e-6 per test.
inline constexpr double kZThreshold = 4.5;

struct MeanEstimate {
  double mean = 0.0, standardError = 0.0;
  std::size_t count = 0;

  static MeanEstimate of(const std::vector<double>& samples) {
    MeanEstimate e;
    e.count = samples.size();
    for (double s : samples) e.mean += s;
    e.mean /= double(e.count);
    double var = 0.0;
    for (double s : samples) var += (s - e.mean) * (s - e.mean);
    var /= double(e.count - 1);
    e.standardError = std::sqrt(var / double(e.count));
    return e;
  }
  // Standard errors between this mean and `reference` (a closed form).
  double z(double reference) const {
    return standardError > 0.0 ? (mean - reference) / standardError : (mean == reference ? 0.0 : INFINITY);
  }
  std::string describe(double reference) const {
    std::ostringstream s;
    s << "mean " << mean << " ± " << standardError << " (n = " << count << "), reference " << reference
      << ", z = " << z(reference);
    return s.str();
  }
};

}  // namespace phosphor::test
