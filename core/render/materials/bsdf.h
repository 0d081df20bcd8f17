#pragma once
// The contract every material type implements (DESIGN.md §3). Materials are
// alternatives of one std::variant (material.h), dispatched once per
// vertex, never per lane. All directions are in the local shading frame
// (z = shading normal), unit length, pointing away from the surface:
// wo toward the previous vertex (the camera side), wi toward the next one.
//
// Each material type M provides:
//
//   LaneSpectrum eval(const ShadingPoint& sp, Vec3 wo, Vec3 wi,
//                     const WavelengthSample& lambda) const;
//       f(wo, wi, λ_j) · |cos θ_i| for every lane j; zero for delta lobes.
//
//   LaneSpectrum pdf(const ShadingPoint& sp, Vec3 wo, Vec3 wi,
//                    const WavelengthSample& lambda) const;
//       For every lane j, the solid-angle density with which sample() would
//       have produced wi had λ_j been the hero. Zero for delta lobes.
//
//   std::optional<BsdfSample> sample(const ShadingPoint& sp, Vec3 wo, Vec2 u,
//                                    double uLobe,
//                                    const WavelengthSample& lambda) const;
//       Samples wi at the hero wavelength lambda.lambda[0] and evaluates
//       every lane on that same wi. std::nullopt means sampling failed
//       (the path ends; this is not an error).
//
//   bool hasNonDeltaLobe() const;
//       False for purely specular materials: next-event estimation is
//       skipped at such vertices.

#include <optional>

#include "core/math.h"
#include "core/render/shared/lane_spectrum.h"

namespace phosphor {

// What a material may look at besides directions and wavelengths.
struct ShadingPoint {
  Vec2 uv{0.0f};  // surface parameterisation, for textures
  // The material's reflectance table (Material::reflectanceTable) at the
  // lanes of the call's tuple, when the integrator keeps it for the path
  // (PathScratch): a path's vertices on one material then share one
  // lookup per lane. Null otherwise: the material looks the table up.
  const LaneSpectrum* tableReflectance = nullptr;
};

struct BsdfSample {
  Vec3 wi;
  // f(wo, wi, λ_j) · |cos θ_i| per lane. For a delta lobe, the delta's
  // coefficient: the value that divided by pdf gives the sample weight.
  LaneSpectrum f;
  // Per lane j: the density (non-delta) or discrete lobe probability (delta)
  // with which sampling at hero λ_j would have produced this wi. A lane
  // whose delta direction differs from the hero's (dispersion) has pdf 0
  // and f 0: the hero carries on alone (DESIGN.md §3).
  LaneSpectrum pdf;
  bool delta = false;
  // The hero's direction depends on λ (a dispersive delta): the other
  // lanes have pdf 0 here. (Terminating the secondary lanes, the
  // mainstream option, is decided per material: Material::isDispersive.)
  bool dispersive = false;
};

}  // namespace phosphor
