#include "core/render/materials/fresnel.h"

#include <algorithm>
#include <cmath>
#include <complex>

namespace phosphor {

double fresnelDielectric(double cosThetaI, double eta) {
  cosThetaI = std::clamp(cosThetaI, -1.0, 1.0);
  if (cosThetaI < 0.0) {  // incident from inside: swap the media
    eta = 1.0 / eta;
    cosThetaI = -cosThetaI;
  }
  // Snell: sin θ_t = sin θ_i / η.
  double sin2T = (1.0 - cosThetaI * cosThetaI) / (eta * eta);
  if (sin2T >= 1.0) return 1.0;  // total internal reflection
  double cosT = std::sqrt(1.0 - sin2T);
  double rs = (cosThetaI - eta * cosT) / (cosThetaI + eta * cosT);
  double rp = (eta * cosThetaI - cosT) / (eta * cosThetaI + cosT);
  return 0.5 * (rs * rs + rp * rp);
}

double fresnelConductor(double cosThetaI, double eta, double k) {
  if (!(cosThetaI > 0.0)) return 1.0;
  cosThetaI = std::min(cosThetaI, 1.0);
  using C = std::complex<double>;
  const C n2 = C(eta, k) * C(eta, k);
  const double sin2I = 1.0 - cosThetaI * cosThetaI;
  // Principal root: Re w ≥ 0, and Im w ≥ 0 because Im n² = 2ηk ≥ 0.
  const C w = std::sqrt(n2 - sin2I);
  const C rs = (cosThetaI - w) / (cosThetaI + w);
  const C rp = (n2 * cosThetaI - w) / (n2 * cosThetaI + w);
  return 0.5 * (std::norm(rs) + std::norm(rp));
}

}  // namespace phosphor
