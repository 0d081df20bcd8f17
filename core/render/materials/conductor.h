#pragma once
// A metal: Fresnel reflection with the complex IOR η(λ) + i k(λ) of the
// conductor (fresnel.h), either a smooth mirror or a rough GGX surface.
// Implements the contract of bsdf.h for the front side (z > 0); the back
// side is black here, and Material (material.h) mirrors directions for
// two-sided surfaces. Roughness is GGX α (microfacet.h); 0 means smooth.
//
// Smooth (delta):
//   sample wi = (−wo.x, −wo.y, wo.z), delta = true; per lane f_j =
//          F(cos θ_o; η(λ_j), k(λ_j)) (the delta's coefficient) and pdf_j = 1
//          (the direction does not depend on λ, so every lane would have
//          chosen it). eval and pdf are 0.
// Rough (Cook–Torrance with GGX, Walter et al. 2007, eq. 20):
//   eval   f·cos θ_i = F(wo·h; λ_j) D(h) G2(wo, wi) / (4 cos θ_o),
//          h = (wo + wi)/|wo + wi|, G2 height-correlated (microfacet.h).
//   pdf    D_wo(h) / (4 wo·h), the same on every lane (visible-normal
//          sampling does not depend on λ).
//   sample h from the visible normals of wo (Heitz 2018), wi = reflect(wo, h);
//          std::nullopt when wi falls below the horizon. f and pdf are the
//          values eval() and pdf() return at the returned wi, exactly.
// Both are 0 / std::nullopt when wo.z ≤ 0 or wi.z ≤ 0.
//
// The constructor throws std::invalid_argument unless η and k cover
// 360–830 nm, η > 0, k ≥ 0 and the roughness is finite and ≥ 0.

#include <optional>

#include "core/render/shared/lane_spectrum.h"
#include "core/render/materials/bsdf.h"
#include "core/render/materials/microfacet.h"
#include "core/scene/scene_description.h"

namespace phosphor {

class ConductorMaterial {
 public:
  static constexpr bool kHandlesBothSides = false;

  explicit ConductorMaterial(const ConductorDesc& desc);

  LaneSpectrum eval(const ShadingPoint& sp, Vec3 wo, Vec3 wi, const WavelengthSample& lambda) const;
  LaneSpectrum pdf(const ShadingPoint& sp, Vec3 wo, Vec3 wi, const WavelengthSample& lambda) const;
  std::optional<BsdfSample> sample(const ShadingPoint& sp, Vec3 wo, Vec2 u, double uLobe,
                                   const WavelengthSample& lambda) const;
  bool hasNonDeltaLobe() const { return !smooth_; }

  // F(cos θ; η(λ_j), k(λ_j)) per lane.
  LaneSpectrum fresnel(double cosTheta, const WavelengthSample& lambda) const;

 private:
  SpectrumTable eta_, k_;
  bool smooth_;
  GgxDistribution ggx_;
};

}  // namespace phosphor
