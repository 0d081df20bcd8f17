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

#include <memory>
#include <optional>
#include <utility>
#include <variant>

#include "core/render/materials/bsdf.h"
#include "core/render/materials/conductor.h"
#include "core/render/materials/dielectric.h"
#include "core/render/materials/diffuse.h"
#include "core/scene/scene_description.h"
#include "core/render/materials/fluorescence.h"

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
  // A fluorescent surface (docs/fluorescence.md): `diffuse` is its unshifted
  // reflection, `fluorescence` its re-emission.
  Material(DiffuseMaterial diffuse, bool twoSided, std::shared_ptr<const Fluorescence> fluorescence);

  LaneSpectrum eval(const ShadingPoint& sp, Vec3 wo, Vec3 wi, const WavelengthSample& lambda) const;
  LaneSpectrum pdf(const ShadingPoint& sp, Vec3 wo, Vec3 wi, const WavelengthSample& lambda) const;
  std::optional<BsdfSample> sample(const ShadingPoint& sp, Vec3 wo, Vec2 u, double uLobe,
                                   const WavelengthSample& lambda) const;
  // eval and sample in one call, with exactly their results: a diffuse
  // model then evaluates its reflectance table once per vertex, not twice.
  VertexScattering scatter(const ShadingPoint& sp, Vec3 wo, const Vec3* wiLight, Vec2 u, double uLobe,
                           const WavelengthSample& lambda) const;
  bool hasNonDeltaLobe() const;
  // The one table whose values at the lanes are all that its reflectance
  // depends on (a diffuse model without a texture), for an integrator to
  // look up once per tuple (ShadingPoint::tableReflectance); else null.
  const SpectrumTable* reflectanceTable() const {
    const auto* d = std::get_if<DiffuseMaterial>(&model_);
    return d ? d->table() : nullptr;
  }
  // Its scattering depends on λ in direction, not only in value: a
  // dielectric whose IOR varies with λ. DispersionMode::kTerminateSecondary
  // keeps only the hero lane from such a vertex on.
  bool isDispersive() const;

  const MaterialModel& model() const { return model_; }
  bool twoSided() const { return twoSided_; }

  // Fluorescence: null for a material that does not fluoresce. The model is
  // then the elastic reflection alone, and the path tracer chooses between
  // it and the re-emission at each vertex (docs/fluorescence.md §2).
  const Fluorescence* fluorescence() const { return fluorescence_.get(); }
  // The probability of the elastic term, ρ̄ / (ρ̄ + ȳ): ρ̄ the mean of the
  // reflectance over the lanes, ȳ the kernel's mean photon yield. A
  // symmetric function of the tuple, so the same whichever lane is the
  // hero. 1 for a material that does not fluoresce.
  double elasticProbability(const ShadingPoint& sp, const WavelengthSample& lambda) const;
  // The re-emission's directions: a Lambertian lobe of albedo 1 on every
  // lane (the integrator applies κ), evaluated toward *wiLight and sampled
  // by cosine, on the sides the material has. Same pdf as the model's.
  VertexScattering scatterReemission(Vec3 wo, const Vec3* wiLight, Vec2 u) const;

 private:
  MaterialModel model_;
  bool twoSided_;
  std::shared_ptr<const Fluorescence> fluorescence_;  // shared: Material is copied
  double reemissionWeight_ = 0.0;                       // ȳ
};

// Builds the material a description asks for. Invalid parameters throw: an
// InputError (spectral/input_error.h) "FILE:LINE: material 'NAME': ..." when
// the description came from a file (desc.where.file is set), otherwise the
// model's std::invalid_argument unchanged.
Material makeMaterial(const MaterialDesc& desc);

}  // namespace phosphor
