#include "sphere_chi_square.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace phosphor::test {
namespace {

constexpr double kTwoPi = 6.283185307179586476925;

// 4-point Gauss–Legendre nodes and weights on [−1, 1].
constexpr double kNode[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                             0.8611363115940526};
constexpr double kWeight[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                               0.3478548451374538};

DVec3 direction(double z, double phi) {
  double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

double gauss4x4(const DirectionPdf& pdf, double z0, double z1, double p0, double p1) {
  double zc = 0.5 * (z0 + z1), zh = 0.5 * (z1 - z0), pc = 0.5 * (p0 + p1), ph = 0.5 * (p1 - p0);
  double sum = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      sum += kWeight[i] * kWeight[j] * pdf(direction(zc + zh * kNode[i], pc + ph * kNode[j]));
  return sum * zh * ph;
}

double adaptive(const DirectionPdf& pdf, double z0, double z1, double p0, double p1, double whole,
                double tolerance, int depth) {
  double zm = 0.5 * (z0 + z1), pm = 0.5 * (p0 + p1);
  double c[4] = {gauss4x4(pdf, z0, zm, p0, pm), gauss4x4(pdf, zm, z1, p0, pm),
                 gauss4x4(pdf, z0, zm, pm, p1), gauss4x4(pdf, zm, z1, pm, p1)};
  double sum = c[0] + c[1] + c[2] + c[3];
  // Always split twice (16 cells per bin) so that a lobe narrower than the
  // bin is not hidden between the coarse nodes, then refine on demand.
  if (depth >= 12 || (depth >= 2 && std::abs(sum - whole) <= tolerance)) return sum;
  double t = 0.25 * tolerance;
  return adaptive(pdf, z0, zm, p0, pm, c[0], t, depth + 1) +
         adaptive(pdf, zm, z1, p0, pm, c[1], t, depth + 1) +
         adaptive(pdf, z0, zm, pm, p1, c[2], t, depth + 1) +
         adaptive(pdf, zm, z1, pm, p1, c[3], t, depth + 1);
}

}  // namespace

int SphereBins::index(const DVec3& w) const {
  double len = std::sqrt(w.x * w.x + w.y * w.y + w.z * w.z);
  double z = std::clamp(w.z / len, -1.0, 1.0);
  double phi = std::atan2(w.y, w.x);
  if (phi < 0.0) phi += kTwoPi;
  int iz = std::min(static_cast<int>((z + 1.0) * 0.5 * cosThetaBins), cosThetaBins - 1);
  int ip = std::min(static_cast<int>(phi / kTwoPi * phiBins), phiBins - 1);
  return iz * phiBins + ip;
}

double integrateSphereRectangle(const DirectionPdf& pdf, double z0, double z1, double phi0,
                                double phi1, double tolerance) {
  return adaptive(pdf, z0, z1, phi0, phi1, gauss4x4(pdf, z0, z1, phi0, phi1), tolerance, 0);
}

SphereChiSquareResult sphereChiSquare(const DirectionSampler& sample, const DirectionPdf& pdf,
                                      int samples, unsigned long long seed, SphereBins bins) {
  SphereChiSquareResult r;
  r.samples = samples;
  std::vector<double> observed(bins.count() + 1, 0.0), expected(bins.count() + 1, 0.0);
  TestRng rng(seed);
  for (int i = 0; i < samples; ++i) {
    std::optional<DVec3> w = sample(rng);
    if (w) observed[bins.index(*w)] += 1.0;
    else r.failures += 1.0;
  }
  observed.back() = r.failures;
  // Tolerance per bin: a hundredth of the statistical noise of its count,
  // √(E)/N in probability with E = N·mass (never below 1/N samples' worth),
  // so cubature error adds at most ~1e-4 per bin to the statistic.
  const double dz = 2.0 / bins.cosThetaBins, dphi = kTwoPi / bins.phiBins;
  for (int iz = 0; iz < bins.cosThetaBins; ++iz) {
    for (int ip = 0; ip < bins.phiBins; ++ip) {
      double z0 = -1.0 + iz * dz, z1 = -1.0 + (iz + 1) * dz, p0 = ip * dphi, p1 = (ip + 1) * dphi;
      double rough = gauss4x4(pdf, z0, z1, p0, p1);
      double tolerance = 0.01 * std::sqrt(std::max(rough, 1.0 / samples) / samples);
      double mass = adaptive(pdf, z0, z1, p0, p1, rough, tolerance, 0);
      r.pdfIntegral += mass;
      expected[iz * bins.phiBins + ip] = mass * samples;
    }
  }
  expected.back() = std::max(0.0, 1.0 - r.pdfIntegral) * samples;
  r.chiSquare = chiSquareTest(observed, expected);
  return r;
}

std::string SphereChiSquareResult::describe() const {
  std::ostringstream s;
  s << chiSquare.describe() << "; " << samples << " samples, " << failures
    << " failed; pdf integrates to " << pdfIntegral;
  return s.str();
}

}  // namespace phosphor::test
