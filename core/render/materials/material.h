#pragma once
// A surface's material: one of the material models (each implementing the
// contract of bsdf.h) plus the two-sided flag. eval, pdf, sample and
// hasNonDeltaLobe dispatch once per call with std::visit; the models loop
// over the lanes themselves. Directions are in the local shading frame.
//
// Sides:
//   - Diffuse and conductor models describe the front (z > 0). One-sided:
//     wo.z ≤ 0 is black (eval and pdf 0, sample std::nullopt). Two-sided:
//     when wo.z < 0 both wo and wi are mirrored to the front (z → −z), the
//     model is called, and a sampled wi is mirrored back; the back is then
//     the front's mirror image.
//   - Dielectrics are two-sided by nature (the inside is the −z side) and
//     ignore the flag.

#include <optional>
#include <utility>
#include <variant>

#include "core/render/materials/bsdf.h"
#include "core/render/materials/conductor.h"
#include "core/render/materials/dielectric.h"
#include "core/render/materials/diffuse.h"
#include "core/scene/scene_description.h"

namespace phosphor {

using MaterialModel = std::variant<DiffuseMaterial, ConductorMaterial, DielectricMaterial>;

// What a path vertex asks of its material: eval toward the sampled light
// direction (when there is one) and a BSDF sample.
struct VertexScattering {
  LaneSpectrum fLight{0.0};  // eval(sp, wo, *wiLight, lambda); zero without wiLight
  std::optional<BsdfSample> sampled;  // sample(sp, wo, u, uLobe, lambda)
};

class Material {
 public:
  Material(MaterialModel model, bool twoSided) : model_(std::move(model)), twoSided_(twoSided) {}

  LaneSpectrum eval(const ShadingPoint& sp, Vec3 wo, Vec3 wi, const WavelengthSample& lambda) const;
  LaneSpectrum pdf(const ShadingPoint& sp, Vec3 wo, Vec3 wi, const WavelengthSample& lambda) const;
  std::optional<BsdfSample> sample(const ShadingPoint& sp, Vec3 wo, Vec2 u, double uLobe,
                                   const WavelengthSample& lambda) const;
  // eval and sample in one call, with exactly their results: a diffuse
  // model then evaluates its reflectance table once per vertex, not twice.
  VertexScattering scatter(const ShadingPoint& sp, Vec3 wo, const Vec3* wiLight, Vec2 u, double uLobe,
                           const WavelengthSample& lambda) const;
  bool hasNonDeltaLobe() const;
  // Its scattering depends on λ in direction, not only in value: a
  // dielectric whose IOR varies with λ. DispersionMode::kTerminateSecondary
  // keeps only the hero lane from such a vertex on.
  bool isDispersive() const;

  const MaterialModel& model() const { return model_; }
  bool twoSided() const { return twoSided_; }

 private:
  MaterialModel model_;
  bool twoSided_;
};

// Builds the material a description asks for. Invalid parameters throw: an
// InputError (spectral/input_error.h) "FILE:LINE: material 'NAME': ..." when
// the description came from a file (desc.where.file is set), otherwise the
// model's std::invalid_argument unchanged.
Material makeMaterial(const MaterialDesc& desc);

}  // namespace phosphor
