#pragma once
// A dielectric interface (glass, water): Fresnel reflection and refraction
// with the spectral IOR η(λ) = n_inside / n_outside (ior.h), smooth (delta)
// or rough (GGX, Walter et al. 2007). Implements the contract of bsdf.h on
// both sides: the inside is the −z side, and wo may lie on either.
//
// Conventions:
//   - η_rel(λ) = n(wi side) / n(wo side): η(λ) when wo is outside (wo.z > 0),
//     1/η(λ) when wo is inside.
//   - Radiance transport. We trace from the camera, so f carries radiance:
//     across the interface L/n² is conserved and the transmitted f includes
//     the factor (n_wo / n_wi)² = 1/η_rel². Consequences (tested):
//       reciprocity   f(wo, wi) / n_wo² = f(wi, wo) / n_wi²  (Veach 1997, eq. 5.14),
//                     i.e. eval(wo, wi)/(|cos θ_i| n_wo²) = eval(wi, wo)/(|cos θ_o| n_wi²);
//                     reflection is plainly symmetric;
//       energy        ∫ (f_R + η_rel² f_T) |cos θ_i| dω_i ≤ 1, = 1 when smooth.
//   - Lanes. The hero λ_0 chooses the lobe and the refracted direction; every
//     lane j is evaluated with its own η(λ_j) (DESIGN.md §3).
//
// Smooth (roughness 0, or a constant η = 1 whatever the roughness: an
// index-matched interface has no visible microfacets):
//   sample reflect with probability F_0 = F(cos θ_o; η_rel(λ_0)) when uLobe <
//          F_0, else refract at η_rel(λ_0). delta = true. Per lane j, with
//          F_j = F(cos θ_o; η_rel(λ_j)):
//            reflection: f_j = pdf_j = F_j (the direction is λ-independent);
//            refraction, η not dispersive: pdf_j = 1 − F_j,
//                        f_j = (1 − F_j) / η_rel(λ_j)²;
//            refraction, η dispersive: lane 0 as above, lanes j ≠ 0 have
//                        f_j = pdf_j = 0, and dispersive = true.
//          eval and pdf are 0.
// Rough (Walter et al. 2007, "Microfacet Models for Refraction through Rough
// Surfaces", EGSR; GGX, height-correlated G2, see microfacet.h). In the frame
// mirrored so that wo.z > 0, with η = η_rel(λ_j) for lane j:
//   reflection (wi.z > 0): h = (wo + wi)/|·|, F = F(wo·h; η),
//     eval = F D(h) G2r(wo, wi) / (4 cos θ_o)                 (eq. 20)
//     pdf  = F D_wo(h) / (4 wo·h)          (Jacobian eq. 14; D_wo of Heitz 2018)
//   transmission (wi.z < 0): h = ±(wo + η wi)/|·| with h.z > 0, requiring
//     wo·h > 0 > wi·h, F = F(wo·h; η),
//     eval = (1 − F) D(h) G2t(wo, wi) (wo·h) |wi·h| / (cos θ_o (wo·h + η wi·h)²)
//            (eq. 21 times 1/η² for radiance)
//     pdf  = (1 − F) D_wo(h) η² |wi·h| / (wo·h + η wi·h)²   (Jacobian eq. 17)
//   sample h from the visible normals of wo at the hero's mirrored frame,
//     reflect if uLobe < F(wo·h; η_rel(λ_0)) else refract at η_rel(λ_0);
//     std::nullopt if the direction lands on the wrong side. f and pdf are
//     exactly eval() and pdf() at the returned wi, for every lane: a rough
//     dispersive dielectric is MIS-able across lanes.
//
// The constructor throws std::invalid_argument for an invalid IOR (ior.h) or
// roughness.

#include <optional>

#include "core/render/shared/lane_spectrum.h"
#include "core/render/materials/bsdf.h"
#include "core/render/materials/ior.h"
#include "core/render/materials/microfacet.h"
#include "core/scene/scene_description.h"

namespace phosphor {

class DielectricMaterial {
 public:
  // Both sides are part of the model (refraction connects them).
  static constexpr bool kHandlesBothSides = true;

  explicit DielectricMaterial(const DielectricDesc& desc);

  LaneSpectrum eval(const ShadingPoint& sp, Vec3 wo, Vec3 wi, const WavelengthSample& lambda) const;
  LaneSpectrum pdf(const ShadingPoint& sp, Vec3 wo, Vec3 wi, const WavelengthSample& lambda) const;
  std::optional<BsdfSample> sample(const ShadingPoint& sp, Vec3 wo, Vec2 u, double uLobe,
                                   const WavelengthSample& lambda) const;
  bool hasNonDeltaLobe() const { return !smooth_; }

  const Ior& ior() const { return ior_; }
  bool smooth() const { return smooth_; }

 private:
  struct LobeValue {
    double f = 0.0, pdf = 0.0;
  };
  // The rough lobes for wo.z > 0 (mirrored frame), eta = n(wi side)/n(wo side) when wi.z < 0.
  LobeValue evalRough(const DVec3& wo, const DVec3& wi, double eta) const;
  // eval and pdf of every lane at once (rough only).
  void evalLanes(Vec3 wo, Vec3 wi, const WavelengthSample& lambda, LaneSpectrum& f,
                 LaneSpectrum& pdf) const;
  std::optional<BsdfSample> sampleSmooth(Vec3 wo, double uLobe, const WavelengthSample& lambda) const;

  Ior ior_;
  bool smooth_;
  GgxDistribution ggx_;
};

}  // namespace phosphor
