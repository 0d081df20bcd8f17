#pragma once
// Statistics of the validation tests. Each scene is measured in R
// independent runs (the seed changes every scramble, so the run means are
// independent and identically distributed), and the standard error is the
// spread of the run means over √R: the same idea as the batches behind a
// single run's own standard errors (irradiance_measurement.h, checked by
// sensor_error_coverage_test.cpp), kept here because R runs also average
// away any one seed's luck. The statistic (mean − reference)/SE then follows Student's
// t with R − 1 degrees of freedom; each test compares m readings at a
// family-wise false-alarm rate of kFamilyAlpha (Bonferroni: α = kFamilyAlpha/m
// per reading, two-sided), and states its threshold in standard errors.
//
// Power: a test is only worth having if it can see a 1 % error, so every
// comparison also asserts that its threshold, in lux, is below
// kResolvedRelativeError of the reference (a test may state a coarser
// resolution for a reading, and say why); if not, the sample budget is too
// small for that reading (a failure of the test, not of the renderer).

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/render/scene.h"
#include "integrators/irradiance/irradiance_measurement.h"
#include "support/z_test.h"

namespace phosphor::validation {

inline constexpr double kFamilyAlpha = 1e-3;
inline constexpr double kResolvedRelativeError = 0.01;

// The two-sided critical value t with P(|T| > t) = alpha for Student's T
// with `dof` degrees of freedom (Simpson's rule on its density, bisection).
double studentTCritical(int dof, double alpha);

// The photopic channel (lx) of every reading in each of `runs` runs with
// seeds options.seed, options.seed + 1, …: result[reading][run]. The runs
// are the replicates here, so each run takes kReplicateBatches batches
// whatever options.batches says: the fewer a run's batches, the longer
// each stratified sequence and the less noisy its mean (16 batches spread
// up to 1.9 times more than 2 in sensor_error_coverage_test.cpp).
inline constexpr int kReplicateBatches = 2;
std::vector<std::vector<double>> runMeans(const Scene& scene, const SceneDescription& desc,
                                          IrradianceOptions options, int runs);

// The same as one MeanEstimate of the run means per reading.
std::vector<test::MeanEstimate> measureOverSeeds(const Scene& scene, const SceneDescription& desc,
                                                 IrradianceOptions options, int runs);

struct Comparison {
  std::string what;
  test::MeanEstimate measured;  // the run means
  double reference = 0.0;       // lx
  // The reference's own relative uncertainty (its model's bound, stated by
  // the test); added to the statistical tolerance.
  double referenceTolerance = 0.0;
  // The relative error the comparison must be able to see (its threshold
  // in lux must lie below this fraction of the reference).
  double resolve = kResolvedRelativeError;
};

// EXPECTs every comparison within its Bonferroni-corrected t threshold, and
// that threshold within kResolvedRelativeError of the reference. A zero
// reference (a receiver the lamp cannot reach) requires exactly zero.
// Prints one line per comparison when `verbose` (or any comparison fails).
void expectAgreement(const std::vector<Comparison>& comparisons, bool verbose = false);

}  // namespace phosphor::validation
