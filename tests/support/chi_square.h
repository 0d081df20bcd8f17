#pragma once
// The one chi-square harness for every sampling routine (wavelength
// distributions now; BSDFs and lights later). A test bins its samples,
// computes expected counts from an independent truth (a closed form or a
// double-precision integral that does not call the code under test), and
// asks for the p-value of Pearson's statistic.

#include <span>
#include <string>
#include <vector>

namespace phosphor::test {

// Significance of each chi-square test in the suite. With a few dozen such
// tests the family-wise false-alarm rate stays below 0.5 %; the seeds are
// fixed, so a pass is reproducible.
inline constexpr double kChiSquareAlpha = 1e-4;

struct ChiSquareResult {
  double statistic = 0.0;
  int degreesOfFreedom = 0;
  double pValue = 0.0;
  // Samples that fell where the expected count is zero: a sampler that puts
  // mass where the density is zero fails regardless of the statistic.
  double impossibleSamples = 0.0;
  std::string describe() const;
};

// Adjacent bins are merged until each expected count reaches minExpected
// (the usual validity condition for Pearson's test); expected counts must
// sum to the observed total.
ChiSquareResult chiSquareTest(std::span<const double> observed, std::span<const double> expected,
                              double minExpected = 5.0);

// Q(k/2, x/2): the probability that a chi-square variable with k degrees of
// freedom exceeds x (regularised upper incomplete gamma function).
double chiSquareSurvival(double x, int degreesOfFreedom);

// A uniform double in [0, 1) from a 64-bit generator state (SplitMix64):
// deterministic across platforms, unlike std::uniform_real_distribution.
class TestRng {
 public:
  explicit TestRng(unsigned long long seed) : state_(seed) {}
  double uniform();

 private:
  unsigned long long state_;
};

}  // namespace phosphor::test
