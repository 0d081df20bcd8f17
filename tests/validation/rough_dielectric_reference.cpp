#include "validation/rough_dielectric_reference.h"

#include <cmath>
#include <vector>

#include "core/math.h"
#include "validation/gauss_legendre.h"

namespace phosphor::validation {
namespace {

constexpr double kPiD = 3.14159265358979323846;

// GGX Smith Λ for a direction at |cos θ| = c.
double lambda(double c, double alpha) {
  c = std::abs(c);
  if (c >= 1.0) return 0.0;
  if (c <= 0.0) return INFINITY;
  double tan2 = (1.0 - c * c) / (c * c);
  return 0.5 * (std::sqrt(1.0 + alpha * alpha * tan2) - 1.0);
}

double g2(double ci, double co, double alpha, MaskingShadowing kind) {
  double li = lambda(ci, alpha), lo = lambda(co, alpha);
  if (!std::isfinite(li) || !std::isfinite(lo)) return 0.0;
  if (kind == MaskingShadowing::kSeparable) return 1.0 / ((1.0 + li) * (1.0 + lo));
  // Euler's beta function B(1 + Λi, 1 + Λo).
  return std::exp(std::lgamma(1.0 + li) + std::lgamma(1.0 + lo) - std::lgamma(2.0 + li + lo));
}

}  // namespace

double fresnelDielectric(double c, double eta) {
  double g2 = eta * eta - 1.0 + c * c;
  if (g2 < 0.0) return 1.0;
  double g = std::sqrt(g2);
  double a = (g - c) / (g + c), b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
  return 0.5 * a * a * (1.0 + b * b);
}

double smoothTransmittedIrradianceOverRadiance(double eta) {
  // From a denser medium nothing passes below the critical cosine, where
  // 1 − F vanishes like a square root: integrate from there.
  const double lo = eta < 1.0 ? std::sqrt(1.0 - eta * eta) : 0.0;
  GaussLegendre r(400);
  double s = 0.0;
  for (int i = 0; i < 400; ++i) {
    // μ = lo + (1 − lo) x², which also smooths the square root at lo.
    double x = r.x[i], mu = lo + (1.0 - lo) * x * x;
    s += r.w[i] * 2.0 * x * (1.0 - lo) * (1.0 - fresnelDielectric(mu, eta)) * mu;
  }
  return 2.0 * kPiD * s;
}

double transmittedIrradianceOverRadiance(const RoughTransmission& p) {
  const GaussLegendre mu(p.nodes), tr(p.nodes), phi(2 * p.nodes);
  const double a = p.alpha, etaIn = 1.0 / p.eta;  // n_lamp / n_receiver, for refraction
  double total = 0.0;
  for (int i = 0; i < p.nodes; ++i) {
    // i in the xz plane (azimuthal symmetry: the φ_i integral is 2π).
    const double ci = mu.x[i], si = std::sqrt(1.0 - ci * ci);
    const DVec3 wi(si, 0.0, ci);
    double inner = 0.0;
    for (int j = 0; j < p.nodes; ++j) {
      const double t = tr.x[j], u = 1.0 - (1.0 - t) * (1.0 - t), dudt = 2.0 * (1.0 - t);
      // tan²θ_h = α² u / (1 − u), so cos θ_h = √((1 − u) / (1 − u + α² u)).
      const double ch = std::sqrt((1.0 - u) / (1.0 - u + a * a * u)), sh = std::sqrt(1.0 - ch * ch);
      for (int k = 0; k < 2 * p.nodes; ++k) {
        // φ_h over [0, π], doubled (the integrand is even in φ_h).
        const double ph = kPiD * phi.x[k];
        const DVec3 h(sh * std::cos(ph), sh * std::sin(ph), ch);
        const double c = glm::dot(wi, h);
        if (c <= 0.0) continue;
        // Refraction through the facet h (Walter et al. eq. 40): light
        // travelling along −i leaves along o.
        const double k2 = 1.0 - etaIn * etaIn * (1.0 - c * c);
        if (k2 <= 0.0) continue;  // total internal reflection: nothing is transmitted
        const DVec3 o = (etaIn * c - std::sqrt(k2)) * h - etaIn * wi;
        if (o.z >= 0.0) continue;  // would leave on the lamp's side
        const double f = fresnelDielectric(c, p.eta);
        // D(h) cos θ_h dω_h = du dφ / 2π; the integrand of (R.1) over D(h) cos θ_h.
        const double value = c * (1.0 - f) * g2(ci, o.z, a, p.g2) / ch;
        inner += tr.w[j] * dudt * phi.w[k] * kPiD * value / (2.0 * kPiD) * 2.0;
      }
    }
    total += mu.w[i] * inner;
  }
  return 2.0 * kPiD * total;
}

}  // namespace phosphor::validation
