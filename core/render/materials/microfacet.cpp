#include "core/render/materials/microfacet.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/render/shared/sampling.h"

namespace phosphor {
namespace {

// ln Γ(x) for x ≥ 1: the recurrence Γ(x) = Γ(x + 1)/x lifts x to ≥ 12, then
// Stirling's series to the x⁻⁹ term (truncation error below 3e-15 there).
// Written out rather than std::lgamma, which writes the global signgam.
double logGamma(double x) {
  double shift = 0.0;
  if (x < 12.0) {
    double product = 1.0;
    while (x < 12.0) product *= x++;
    shift = std::log(product);
  }
  double inv = 1.0 / x, inv2 = inv * inv;
  double series =
      inv * (1.0 / 12 - inv2 * (1.0 / 360 - inv2 * (1.0 / 1260 - inv2 * (1.0 / 1680 - inv2 / 1188))));
  return (x - 0.5) * std::log(x) - x + 0.91893853320467274178 + series - shift;
}

}  // namespace

GgxDistribution::GgxDistribution(double alpha) : alpha_(std::max(alpha, kMinAlpha)) {}

double GgxDistribution::d(const DVec3& m) const {
  if (m.z <= 0.0) return 0.0;
  double a2 = alpha_ * alpha_;
  double t = (m.x * m.x + m.y * m.y) / a2 + m.z * m.z;
  return 1.0 / (kPiD * a2 * t * t);
}

double GgxDistribution::smithLambda(const DVec3& w) const {
  double z2 = w.z * w.z;
  if (z2 == 0.0) return std::numeric_limits<double>::infinity();
  double a2tan2 = alpha_ * alpha_ * (w.x * w.x + w.y * w.y) / z2;
  // (√(1 + x) − 1)/2 written without the cancellation for small x.
  return 0.5 * a2tan2 / (std::sqrt(1.0 + a2tan2) + 1.0);
}

double GgxDistribution::g1(const DVec3& w) const { return 1.0 / (1.0 + smithLambda(w)); }

double GgxDistribution::g2Reflection(const DVec3& wo, const DVec3& wi) const {
  return 1.0 / (1.0 + smithLambda(wo) + smithLambda(wi));
}

double GgxDistribution::g2Transmission(const DVec3& wo, const DVec3& wi) const {
  double lo = smithLambda(wo), li = smithLambda(wi);
  if (!std::isfinite(lo) || !std::isfinite(li)) return 0.0;
  return std::exp(logGamma(1.0 + lo) + logGamma(1.0 + li) - logGamma(2.0 + lo + li));
}

DVec3 GgxDistribution::sampleVisible(const DVec3& wo, double u1, double u2) const {
  // Heitz 2018, Listing 1: stretch wo to the hemisphere configuration, sample
  // the projected area of the unit hemisphere, unstretch the normal.
  DVec3 vh = glm::normalize(DVec3(alpha_ * wo.x, alpha_ * wo.y, wo.z));
  double lensq = vh.x * vh.x + vh.y * vh.y;
  DVec3 t1 = lensq > 0.0 ? DVec3(-vh.y, vh.x, 0.0) / std::sqrt(lensq) : DVec3(1.0, 0.0, 0.0);
  DVec3 t2 = glm::cross(vh, t1);
  double r = std::sqrt(u1), phi = 2.0 * kPiD * u2;
  double p1 = r * std::cos(phi), p2 = r * std::sin(phi);
  double s = 0.5 * (1.0 + vh.z);
  p2 = (1.0 - s) * std::sqrt(std::max(0.0, 1.0 - p1 * p1)) + s * p2;
  DVec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
  return glm::normalize(DVec3(alpha_ * nh.x, alpha_ * nh.y, std::max(0.0, nh.z)));
}

double GgxDistribution::pdfVisible(const DVec3& wo, const DVec3& m) const {
  double cosOM = glm::dot(wo, m);
  if (wo.z <= 0.0 || cosOM <= 0.0) return 0.0;
  return g1(wo) * cosOM * d(m) / wo.z;
}

}  // namespace phosphor
