#include "core/render/materials/diffuse.h"

#include <stdexcept>

#include "core/render/materials/local_directions.h"
#include "core/render/materials/material.h"
#include "core/render/materials/parameter_checks.h"
#include "core/render/shared/sampling.h"

namespace phosphor {

DiffuseMaterial::DiffuseMaterial(const DiffuseDesc& desc) : reflectance_(desc.reflectance) {
  if (desc.texture) {
    texture_ = RgbTexture::load(desc.texture->file);
    basis_ = desc.texture->basis;
    return;
  }
  requireValuesWithin(reflectance_, 0.0, 1.0, "diffuse reflectance");
}

LaneSpectrum DiffuseMaterial::reflectance(const ShadingPoint& sp, const WavelengthSample& lambda) const {
  LaneSpectrum r;
  if (texture_) {
    Vec3 c = glm::clamp(texture_->rgb(sp.uv), Vec3(0.0f), Vec3(1.0f));
    Vector3d rgb{c.x, c.y, c.z};
    for (int j = 0; j < kLanes; ++j) r[j] = basis_->reflectance(rgb, lambda.lambda[j]);
    return r;
  }
  if (sp.tableReflectance) return *sp.tableReflectance;
  for (int j = 0; j < kLanes; ++j) r[j] = reflectance_.eval(lambda.lambda[j]);
  return r;
}

LaneSpectrum DiffuseMaterial::eval(const ShadingPoint& sp, Vec3 wo, Vec3 wi,
                                   const WavelengthSample& lambda) const {
  if (wo.z <= 0.0f || wi.z <= 0.0f) return LaneSpectrum(0.0);
  return reflectance(sp, lambda) * (static_cast<double>(wi.z) * kInvPiD);
}

VertexScattering DiffuseMaterial::scatter(const ShadingPoint& sp, Vec3 wo, const Vec3* wiLight, Vec2 u,
                                          const WavelengthSample& lambda) const {
  // The same expressions as eval() and sample(), sharing reflectance().
  VertexScattering v;
  if (wo.z <= 0.0f) return v;
  Vec3 wi = toFloat(sampleCosineHemisphere(u.x, u.y));
  bool lightLit = wiLight && wiLight->z > 0.0f;
  if (!lightLit && wi.z <= 0.0f) return v;
  LaneSpectrum r = reflectance(sp, lambda);
  if (lightLit) v.fLight = r * (static_cast<double>(wiLight->z) * kInvPiD);
  if (wi.z > 0.0f) {
    BsdfSample& s = v.sampled.emplace();  // in place: a copy stalls on its narrow stores
    s.wi = wi;
    s.f = r * (static_cast<double>(wi.z) * kInvPiD);
    s.pdf = pdf(sp, wo, wi, lambda);
  }
  return v;
}

LaneSpectrum DiffuseMaterial::pdf(const ShadingPoint&, Vec3 wo, Vec3 wi,
                                  const WavelengthSample&) const {
  if (wo.z <= 0.0f) return LaneSpectrum(0.0);
  return LaneSpectrum(cosineHemispherePdf(wi.z));
}

std::optional<BsdfSample> DiffuseMaterial::sample(const ShadingPoint& sp, Vec3 wo, Vec2 u, double,
                                                  const WavelengthSample& lambda) const {
  if (wo.z <= 0.0f) return std::nullopt;
  Vec3 wi = toFloat(sampleCosineHemisphere(u.x, u.y));
  if (wi.z <= 0.0f) return std::nullopt;
  BsdfSample s;
  s.wi = wi;
  s.f = eval(sp, wo, wi, lambda);
  s.pdf = pdf(sp, wo, wi, lambda);
  return s;
}

}  // namespace phosphor
