#pragma once
// Lambertian reflection with a spectral reflectance R(λ), a measured table
// or an RGB texture turned into spectra by the basis of spectral/srgb_basis.h:
//   f(wo, wi, λ) = R(λ) / π   for wo.z > 0 and wi.z > 0, else 0,
//   R(λ) = r b_r(λ) + g b_g(λ) + b b_b(λ),  (r, g, b) = clamp(texture(sp.uv), 0, 1)
// (Mallett and Yuksel 2019: the basis is linear, so the texture's bilinear
// filtering of RGB is exactly filtering of the spectra.)
// Implements the contract of bsdf.h for the front side (z > 0); the back
// side is black here, and Material (material.h) mirrors directions for
// two-sided surfaces.
//
//   eval   R(λ_j) cos θ_i / π per lane.
//   pdf    cos θ_i / π on every lane (sampling does not depend on λ).
//   sample cosine-weighted hemisphere (core/render/shared/sampling.h); f and pdf are the
//          values eval() and pdf() return at the returned wi, exactly.
//          std::nullopt when wo.z ≤ 0 or the sample lands on the horizon.
//
//   scatter  eval toward the light sample and sample, in one call that looks
//          the reflectance up once: exactly eval()'s and sample()'s values.
//
//   eval, sample and scatter look the texture up once per call (at sp.uv); pdf never.
//
// The constructor throws std::invalid_argument when the reflectance has
// values outside [0, 1], or when the texture cannot be read (texture.h).

#include <memory>
#include <optional>

#include "core/render/shared/lane_spectrum.h"
#include "core/render/materials/bsdf.h"
#include "core/render/materials/texture.h"
#include "core/scene/scene_description.h"

namespace phosphor {

struct VertexScattering;  // material.h

class DiffuseMaterial {
 public:
  // This model describes the front side only.
  static constexpr bool kHandlesBothSides = false;

  explicit DiffuseMaterial(const DiffuseDesc& desc);

  LaneSpectrum eval(const ShadingPoint& sp, Vec3 wo, Vec3 wi, const WavelengthSample& lambda) const;
  LaneSpectrum pdf(const ShadingPoint& sp, Vec3 wo, Vec3 wi, const WavelengthSample& lambda) const;
  std::optional<BsdfSample> sample(const ShadingPoint& sp, Vec3 wo, Vec2 u, double uLobe,
                                   const WavelengthSample& lambda) const;
  bool hasNonDeltaLobe() const { return true; }
  // eval toward *wiLight (if given) and sample, with R(λ_j) looked up once.
  VertexScattering scatter(const ShadingPoint& sp, Vec3 wo, const Vec3* wiLight, Vec2 u,
                           const WavelengthSample& lambda) const;

  // R(λ_j) at the shading point, per lane: the table, or the texel at sp.uv
  // through the basis.
  LaneSpectrum reflectance(const ShadingPoint& sp, const WavelengthSample& lambda) const;

  // Null without a texture.
  const RgbTexture* texture() const { return texture_.get(); }
  // The reflectance table; null with a texture, whose spectra vary with sp.
  const SpectrumTable* table() const { return texture_ ? nullptr : &reflectance_; }

 private:
  SpectrumTable reflectance_;
  std::shared_ptr<const RgbTexture> texture_;  // shared: Material is copied
  std::optional<SrgbBasis> basis_;
};

}  // namespace phosphor
