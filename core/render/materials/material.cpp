#include "core/render/materials/material.h"

#include <stdexcept>
#include <type_traits>

#include "core/render/materials/local_directions.h"
#include "core/render/shared/sampling.h"
#include "spectral/spectrum_integral.h"
#include "spectral/input_error.h"

namespace phosphor {
namespace {

// Mirrors wo (and wi) to the front when a front-only model is two-sided.
template <class Model>
bool mirrorToFront(const Model&, bool twoSided, Vec3 wo) {
  return !Model::kHandlesBothSides && twoSided && wo.z < 0.0f;
}

}  // namespace

LaneSpectrum Material::eval(const ShadingPoint& sp, Vec3 wo, Vec3 wi,
                            const WavelengthSample& lambda) const {
  return std::visit(
      [&](const auto& m) {
        if (mirrorToFront(m, twoSided_, wo)) return m.eval(sp, otherSide(wo), otherSide(wi), lambda);
        return m.eval(sp, wo, wi, lambda);
      },
      model_);
}

LaneSpectrum Material::pdf(const ShadingPoint& sp, Vec3 wo, Vec3 wi,
                           const WavelengthSample& lambda) const {
  return std::visit(
      [&](const auto& m) {
        if (mirrorToFront(m, twoSided_, wo)) return m.pdf(sp, otherSide(wo), otherSide(wi), lambda);
        return m.pdf(sp, wo, wi, lambda);
      },
      model_);
}

std::optional<BsdfSample> Material::sample(const ShadingPoint& sp, Vec3 wo, Vec2 u, double uLobe,
                                           const WavelengthSample& lambda) const {
  return std::visit(
      [&](const auto& m) {
        if (!mirrorToFront(m, twoSided_, wo)) return m.sample(sp, wo, u, uLobe, lambda);
        std::optional<BsdfSample> s = m.sample(sp, otherSide(wo), u, uLobe, lambda);
        if (s) s->wi = otherSide(s->wi);
        return s;
      },
      model_);
}

VertexScattering Material::scatter(const ShadingPoint& sp, Vec3 wo, const Vec3* wiLight, Vec2 u, double uLobe,
                                   const WavelengthSample& lambda) const {
  return std::visit(
      [&](const auto& m) {
        using M = std::decay_t<decltype(m)>;
        bool mirror = mirrorToFront(m, twoSided_, wo);
        Vec3 woM = mirror ? otherSide(wo) : wo;
        std::optional<Vec3> wiM;
        if (wiLight) wiM = mirror ? otherSide(*wiLight) : *wiLight;
        // Built where it is returned, never assigned: copying ~110 bytes
        // stalls on the narrow stores that wrote them.
        VertexScattering v = [&] {
          if constexpr (std::is_same_v<M, DiffuseMaterial>) {
            return m.scatter(sp, woM, wiM ? &*wiM : nullptr, u, lambda);
          } else {
            return VertexScattering{wiM ? m.eval(sp, woM, *wiM, lambda) : LaneSpectrum(0.0),
                                    m.sample(sp, woM, u, uLobe, lambda)};
          }
        }();
        if (mirror && v.sampled) v.sampled->wi = otherSide(v.sampled->wi);
        return v;
      },
      model_);
}

Material::Material(DiffuseMaterial diffuse, bool twoSided, std::shared_ptr<const Fluorescence> fluorescence)
    : model_(std::move(diffuse)), twoSided_(twoSided), fluorescence_(std::move(fluorescence)) {
  reemissionWeight_ = fluorescence_->meanPhotonYield();
}

double Material::elasticProbability(const ShadingPoint& sp, const WavelengthSample& lambda) const {
  if (!fluorescence_) return 1.0;
  double rho = std::get<DiffuseMaterial>(model_).reflectance(sp, lambda).sum() / kLanes;
  return rho + reemissionWeight_ > 0.0 ? rho / (rho + reemissionWeight_) : 1.0;
}

VertexScattering Material::scatterReemission(Vec3 wo, const Vec3* wiLight, Vec2 u) const {
  VertexScattering v;
  bool mirror = twoSided_ && wo.z < 0.0f;
  if (mirror) wo = otherSide(wo);
  if (wo.z <= 0.0f) return v;
  Vec3 wiL(0.0f);
  if (wiLight) wiL = mirror ? otherSide(*wiLight) : *wiLight;
  if (wiLight && wiL.z > 0.0f) v.fLight = LaneSpectrum(static_cast<double>(wiL.z) * kInvPiD);
  Vec3 wi = toFloat(sampleCosineHemisphere(u.x, u.y));
  if (wi.z > 0.0f) {
    BsdfSample& s = v.sampled.emplace();
    s.wi = mirror ? otherSide(wi) : wi;
    s.f = LaneSpectrum(static_cast<double>(wi.z) * kInvPiD);
    s.pdf = LaneSpectrum(cosineHemispherePdf(wi.z));
  }
  return v;
}

bool Material::isDispersive() const {
  const auto* d = std::get_if<DielectricMaterial>(&model_);
  return d && d->ior().dispersive();
}

bool Material::hasNonDeltaLobe() const {
  return std::visit([](const auto& m) { return m.hasNonDeltaLobe(); }, model_);
}

Material makeMaterial(const MaterialDesc& desc) {
  auto build = [&]() -> MaterialModel {
    return std::visit([](const auto& d) -> MaterialModel {
      using D = std::decay_t<decltype(d)>;
      if constexpr (std::is_same_v<D, DiffuseDesc>) return DiffuseMaterial(d);
      else if constexpr (std::is_same_v<D, ConductorDesc>) return ConductorMaterial(d);
      else if constexpr (std::is_same_v<D, FluorescentDesc>) return DiffuseMaterial(DiffuseDesc{d.reflectance, {}});
      else return DielectricMaterial(d);
    }, desc.model);
  };
  try {
    if (const auto* f = std::get_if<FluorescentDesc>(&desc.model)) {
      auto kernel = f->reradiation ? Fluorescence::Kernel(*f->reradiation)
                                   : Fluorescence::Kernel(StokesEmission(f->excitation, f->emission, f->quantumYield));
      return Material(std::get<DiffuseMaterial>(build()), desc.twoSided,
                      std::make_shared<const Fluorescence>(std::move(kernel)));
    }
    return Material(build(), desc.twoSided);
  } catch (const std::invalid_argument& e) {
    if (desc.where.file.empty()) throw;
    throw InputError(desc.where.file, desc.where.line,
                     "material '" + desc.name + "': " + e.what());
  }
}

}  // namespace phosphor
