#include "core/render/materials/dielectric.h"

#include <cmath>

#include "core/render/materials/fresnel.h"
#include "core/render/materials/local_directions.h"
#include "core/render/materials/parameter_checks.h"

namespace phosphor {
namespace {

bool indexMatched(const Ior& ior) { return !ior.dispersive() && ior.eval(kMaterialLambdaMinNm) == 1.0; }

// η_rel = n(far side) / n(wo side) for a wo on the outside or the inside.
double relativeEta(double eta, bool woOutside) { return woOutside ? eta : 1.0 / eta; }

}  // namespace

DielectricMaterial::DielectricMaterial(const DielectricDesc& desc)
    : ior_(desc.ior), smooth_(desc.roughness == 0.0f), ggx_(desc.roughness) {
  requireValidRoughness(desc.roughness, "dielectric");
  if (indexMatched(ior_)) smooth_ = true;
}

DielectricMaterial::LobeValue DielectricMaterial::evalRough(const DVec3& wo, const DVec3& wi,
                                                            double eta) const {
  LobeValue v;
  if (wi.z > 0.0) {  // reflection
    DVec3 h = glm::normalize(wo + wi);
    double cosO = glm::dot(wo, h);
    if (cosO <= 0.0) return v;
    double fr = fresnelDielectric(cosO, eta);
    v.f = fr * ggx_.d(h) * ggx_.g2Reflection(wo, wi) / (4.0 * wo.z);
    v.pdf = fr * ggx_.pdfVisible(wo, h) / (4.0 * cosO);
    return v;
  }
  if (wi.z < 0.0) {  // transmission through the generalised half vector (Walter eq. 16)
    DVec3 ht = wo + eta * wi;
    double len2 = glm::dot(ht, ht);
    if (!(len2 > 1e-20)) return v;
    DVec3 h = ht / std::sqrt(len2);
    if (h.z < 0.0) h = -h;
    double cosO = glm::dot(wo, h), cosI = glm::dot(wi, h);
    if (cosO <= 0.0 || cosI >= 0.0) return v;
    double ft = 1.0 - fresnelDielectric(cosO, eta);
    if (ft <= 0.0) return v;
    double denom = cosO + eta * cosI;
    denom *= denom;
    v.f = ft * ggx_.d(h) * ggx_.g2Transmission(wo, wi) * cosO * -cosI / (wo.z * denom);
    v.pdf = ft * ggx_.pdfVisible(wo, h) * eta * eta * -cosI / denom;
  }
  return v;
}

void DielectricMaterial::evalLanes(Vec3 woF, Vec3 wiF, const WavelengthSample& lambda,
                                   LaneSpectrum& f, LaneSpectrum& pdf) const {
  f = pdf = LaneSpectrum(0.0);
  if (woF.z == 0.0f || wiF.z == 0.0f) return;
  bool outside = woF.z > 0.0f;
  DVec3 wo = unitDouble(outside ? woF : otherSide(woF));
  DVec3 wi = unitDouble(outside ? wiF : otherSide(wiF));
  if (!ior_.dispersive()) {
    LobeValue v = evalRough(wo, wi, relativeEta(ior_.eval(lambda.lambda[0]), outside));
    f = LaneSpectrum(v.f);
    pdf = LaneSpectrum(v.pdf);
    return;
  }
  for (int j = 0; j < kLanes; ++j) {
    LobeValue v = evalRough(wo, wi, relativeEta(ior_.eval(lambda.lambda[j]), outside));
    f[j] = v.f;
    pdf[j] = v.pdf;
  }
}

LaneSpectrum DielectricMaterial::eval(const ShadingPoint&, Vec3 wo, Vec3 wi,
                                      const WavelengthSample& lambda) const {
  LaneSpectrum f, p;
  if (!smooth_) evalLanes(wo, wi, lambda, f, p);
  return f;
}

LaneSpectrum DielectricMaterial::pdf(const ShadingPoint&, Vec3 wo, Vec3 wi,
                                     const WavelengthSample& lambda) const {
  LaneSpectrum f, p;
  if (!smooth_) evalLanes(wo, wi, lambda, f, p);
  return p;
}

std::optional<BsdfSample> DielectricMaterial::sampleSmooth(Vec3 woF, double uLobe,
                                                           const WavelengthSample& lambda) const {
  bool outside = woF.z > 0.0f;
  double cosO = std::abs(static_cast<double>(woF.z));
  LaneSpectrum eta, fr;
  for (int j = 0; j < kLanes; ++j) {
    eta[j] = relativeEta(ior_.eval(lambda.lambda[j]), outside);
    fr[j] = fresnelDielectric(cosO, eta[j]);
  }
  BsdfSample s;
  s.delta = true;
  if (uLobe < fr[0]) {  // reflection: the same direction for every lane
    s.wi = Vec3(-woF.x, -woF.y, woF.z);
    s.f = s.pdf = fr;
    return s;
  }
  DVec3 wo = unitDouble(outside ? woF : otherSide(woF));
  std::optional<DVec3> wt = refract(wo, DVec3(0.0, 0.0, 1.0), eta[0]);
  if (!wt) return std::nullopt;  // unreachable: F_0 = 1 under total internal reflection
  Vec3 wi = toFloat(*wt);
  s.wi = outside ? wi : otherSide(wi);
  s.dispersive = ior_.dispersive();
  for (int j = 0; j < kLanes; ++j) {
    if (s.dispersive && j != 0) continue;  // another λ refracts elsewhere: f = pdf = 0
    s.pdf[j] = 1.0 - fr[j];
    s.f[j] = (1.0 - fr[j]) / (eta[j] * eta[j]);
  }
  return s;
}

std::optional<BsdfSample> DielectricMaterial::sample(const ShadingPoint&, Vec3 woF, Vec2 u,
                                                     double uLobe,
                                                     const WavelengthSample& lambda) const {
  if (woF.z == 0.0f) return std::nullopt;
  if (smooth_) return sampleSmooth(woF, uLobe, lambda);
  bool outside = woF.z > 0.0f;
  DVec3 wo = unitDouble(outside ? woF : otherSide(woF));
  double eta0 = relativeEta(ior_.eval(lambda.lambda[0]), outside);
  DVec3 m = ggx_.sampleVisible(wo, u.x, u.y);
  double cosO = glm::dot(wo, m);
  if (cosO <= 0.0) return std::nullopt;
  bool reflected = uLobe < fresnelDielectric(cosO, eta0);
  DVec3 wi;
  if (reflected) {
    wi = reflect(wo, m);
  } else {
    std::optional<DVec3> wt = refract(wo, m, eta0);
    if (!wt) return std::nullopt;
    wi = *wt;
  }
  Vec3 wiMirrored = toFloat(wi);
  if (reflected ? wiMirrored.z <= 0.0f : wiMirrored.z >= 0.0f) return std::nullopt;
  BsdfSample s;
  s.wi = outside ? wiMirrored : otherSide(wiMirrored);
  evalLanes(woF, s.wi, lambda, s.f, s.pdf);
  if (!(s.pdf[0] > 0.0)) return std::nullopt;
  return s;
}

}  // namespace phosphor
