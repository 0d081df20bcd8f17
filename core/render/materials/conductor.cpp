#include "core/render/materials/conductor.h"

#include <limits>
#include <stdexcept>

#include "core/render/materials/fresnel.h"
#include "core/render/materials/local_directions.h"
#include "core/render/materials/parameter_checks.h"

namespace phosphor {

ConductorMaterial::ConductorMaterial(const ConductorDesc& desc)
    : eta_(desc.eta), k_(desc.k), smooth_(desc.roughness == 0.0f), ggx_(desc.roughness) {
  requireCoversMaterialRange(eta_, "conductor η");
  requireCoversMaterialRange(k_, "conductor k");
  if (!(eta_.minValue() > 0.0))
    throw std::invalid_argument("conductor η: spectrum '" + eta_.name() + "' must be > 0");
  requireValuesWithin(k_, 0.0, std::numeric_limits<double>::infinity(), "conductor k");
  requireValidRoughness(desc.roughness, "conductor");
}

LaneSpectrum ConductorMaterial::fresnel(double cosTheta, const WavelengthSample& lambda) const {
  LaneSpectrum f;
  for (int j = 0; j < kLanes; ++j)
    f[j] = fresnelConductor(cosTheta, eta_.eval(lambda.lambda[j]), k_.eval(lambda.lambda[j]));
  return f;
}

LaneSpectrum ConductorMaterial::eval(const ShadingPoint&, Vec3 woF, Vec3 wiF,
                                     const WavelengthSample& lambda) const {
  if (smooth_ || woF.z <= 0.0f || wiF.z <= 0.0f) return LaneSpectrum(0.0);
  DVec3 wo = unitDouble(woF), wi = unitDouble(wiF);
  DVec3 h = glm::normalize(wo + wi);
  double common = ggx_.d(h) * ggx_.g2Reflection(wo, wi) / (4.0 * wo.z);
  return fresnel(glm::dot(wo, h), lambda) * common;
}

LaneSpectrum ConductorMaterial::pdf(const ShadingPoint&, Vec3 woF, Vec3 wiF,
                                    const WavelengthSample&) const {
  if (smooth_ || woF.z <= 0.0f || wiF.z <= 0.0f) return LaneSpectrum(0.0);
  DVec3 wo = unitDouble(woF), wi = unitDouble(wiF);
  DVec3 h = glm::normalize(wo + wi);
  return LaneSpectrum(ggx_.pdfVisible(wo, h) / (4.0 * glm::dot(wo, h)));
}

std::optional<BsdfSample> ConductorMaterial::sample(const ShadingPoint& sp, Vec3 woF, Vec2 u, double,
                                                    const WavelengthSample& lambda) const {
  if (woF.z <= 0.0f) return std::nullopt;
  BsdfSample s;
  if (smooth_) {
    s.wi = Vec3(-woF.x, -woF.y, woF.z);
    s.f = fresnel(woF.z, lambda);
    s.pdf = LaneSpectrum(1.0);
    s.delta = true;
    return s;
  }
  DVec3 wo = unitDouble(woF);
  DVec3 wi = reflect(wo, ggx_.sampleVisible(wo, u.x, u.y));
  s.wi = toFloat(wi);
  if (s.wi.z <= 0.0f) return std::nullopt;
  s.f = eval(sp, woF, s.wi, lambda);
  s.pdf = pdf(sp, woF, s.wi, lambda);
  if (!(s.pdf[0] > 0.0)) return std::nullopt;
  return s;
}

}  // namespace phosphor
