#pragma once
// Chi-square test of a sampler of directions on the unit sphere against its
// claimed solid-angle density (BSDFs now; lights later), on top of the
// shared harness in chi_square.h.
//
// Bins: cos θ ∈ [−1, 1] × φ ∈ [0, 2π) in equal steps; both coordinates have
// uniform solid-angle measure (dω = d(cos θ) dφ), so each bin's expected
// mass is ∫∫ pdf dcosθ dφ, computed per bin in double by adaptive 2D
// Gauss–Legendre cubature (a 4×4 rule compared with its four 4×4 children,
// each bin split at least into 4×4 cells, refined until parent and children
// agree to a hundredth of the bin's statistical noise). The cubature never
// calls the sampler, only the density. A lobe so narrow that it hides
// between the nodes of a sixteenth of a bin is missed; the test then fails
// (samples where none are expected) rather than passing wrongly: use finer
// bins for such lobes.
//
// A sampler may fail (return std::nullopt, e.g. a reflection below the
// horizon); the density then integrates to less than one, and failures are
// tested as one more bin with expected mass 1 − ∫ pdf. Samples landing where
// the expected mass is zero fail the test regardless of the statistic.

#include <functional>
#include <optional>
#include <string>

#include "core/math.h"
#include "support/chi_square.h"

namespace phosphor::test {

struct SphereBins {
  int cosThetaBins = 20;
  int phiBins = 40;
  int count() const { return cosThetaBins * phiBins; }
  int index(const DVec3& w) const;  // w need not be normalised
};

struct SphereChiSquareResult {
  ChiSquareResult chiSquare;
  double pdfIntegral = 0.0;  // ∫ pdf over the sphere
  double failures = 0.0;     // samples that returned std::nullopt
  int samples = 0;
  std::string describe() const;
};

using DirectionSampler = std::function<std::optional<DVec3>(TestRng&)>;
using DirectionPdf = std::function<double(const DVec3&)>;

// Draws `samples` directions with `sample` (seeded TestRng(seed)), bins them
// and tests them against `pdf`. Check result.chiSquare.pValue against
// kChiSquareAlpha.
SphereChiSquareResult sphereChiSquare(const DirectionSampler& sample, const DirectionPdf& pdf,
                                      int samples, unsigned long long seed, SphereBins bins = {});

// ∫∫ pdf over one (cos θ, φ) rectangle, adaptively (exposed for tests).
double integrateSphereRectangle(const DirectionPdf& pdf, double z0, double z1, double phi0,
                                double phi1, double tolerance);

}  // namespace phosphor::test
