#include "scene.h"

#include <cmath>

#include "core/shape_builder.h"
#include "spectral/colorimetry.h"
#include "spectral/data_directory.h"
#include "spectral/input_error.h"
#include "spectral/spectrum_catalog.h"
#include "spectral/spectrum_integral.h"

namespace phosphor {

double emissionScale(const EmissionDesc& e, double geometry, const SpectrumTable& photopic,
                     bool isAreaLight, const SourceLocation& where) {
  if (!(e.amount > 0.0) || !std::isfinite(e.amount))
    throw InputError(where.file, where.line, "emission must be finite and positive");
  if (e.unit == EmissionUnit::kRadiometric) {
    if (!(e.spectrum.maxValue() > 0.0))
      throw InputError(where.file, where.line, "emission spectrum is zero everywhere");
    return e.amount;
  }
  double luminous = kKm * integrateProduct(e.spectrum, photopic);  // per unit of table
  if (!(luminous > 0.0))
    throw InputError(where.file, where.line,
                     "emission spectrum has no visible content (K_m ∫ S V dλ = 0), so photometric "
                     "units cannot scale it");
  switch (e.unit) {
    case EmissionUnit::kLuminousFlux:
      return e.amount / (luminous * geometry);
    case EmissionUnit::kLuminance:
      if (!isAreaLight)
        throw InputError(where.file, where.line, "luminance (cd/m²) applies to area lights only");
      return e.amount / luminous;
    case EmissionUnit::kLuminousIntensity:
      if (isAreaLight)
        throw InputError(where.file, where.line,
                         "luminous intensity (cd) applies to point and spot lights only");
      return e.amount / luminous;
    default:
      return e.amount;
  }
}

Scene::Scene(const SceneDescription& desc)
    : cameraDesc_(desc.camera), camera_(desc.camera), sensor_(desc.sensor) {
  SpectrumCatalog catalog = SpectrumCatalog::load(dataDirectory());
  SpectrumTable photopic = catalog.loadSpectrum("V");

  for (const MaterialDesc& m : desc.materials) {
    try {
      materials_.push_back(makeMaterial(m));
    } catch (const std::invalid_argument& e) {
      throw InputError(m.where.file, m.where.line, "material '" + m.name + "': " + e.what());
    }
  }

  std::vector<Light> lights;
  for (const ShapeDesc& s : desc.shapes) {
    BuiltShape built = buildShape(s);
    droppedTriangles_ += built.droppedTriangles;
    auto meshIndex = static_cast<std::uint32_t>(meshes_.size());
    meshes_.push_back(std::move(built.mesh));
    meshMaterial_.push_back(s.material);
    if (s.emission) {
      AreaLight a;
      a.mesh = meshIndex;
      a.twoSided = s.emission->twoSided;
      for (std::size_t t = 0; t < meshes_.back().triangleCount(); ++t) a.area += meshes_.back().triangleArea(t);
      if (!(a.area > 0.0f))
        throw InputError(s.where.file, s.where.line, "emitting shape has zero area");
      double scale = emissionScale(*s.emission, powerFactor(Light{a}), photopic, true, s.where);
      a.radiance = s.emission->spectrum.scaled(scale);
      lights.push_back(std::move(a));
    }
  }
  for (const PointLightDesc& p : desc.pointLights) {
    PointLight l{p.position, {}};
    double scale = emissionScale(p.emission, powerFactor(Light{l}), photopic, false, p.where);
    l.intensity = p.emission.spectrum.scaled(scale);
    lights.push_back(std::move(l));
  }
  for (const SpotLightDesc& s : desc.spotLights) {
    SpotLight l;
    l.position = s.position;
    l.frame = Frame::fromNormal(glm::normalize(s.direction));
    l.cosCone = std::cos(s.coneAngleDeg * kPi / 180.0f);
    l.cosFalloffStart = std::cos(std::min(s.falloffStartDeg, s.coneAngleDeg) * kPi / 180.0f);
    double scale = emissionScale(s.emission, powerFactor(Light{l}), photopic, false, s.where);
    l.intensity = s.emission.spectrum.scaled(scale);
    lights.push_back(std::move(l));
  }
  lights_ = LightSet(std::move(lights), meshes_);
  embree_ = std::make_unique<EmbreeScene>(meshes_);
}

std::size_t Scene::triangleCount() const {
  std::size_t n = 0;
  for (const TriangleMesh& m : meshes_) n += m.triangleCount();
  return n;
}

std::optional<SurfaceHit> Scene::intersect(const Vec3& origin, const Vec3& direction, float tMax) const {
  std::optional<RayHit> hit = embree_->intersect(origin, direction, tMax);
  if (!hit) return std::nullopt;
  const TriangleMesh& m = meshes_[hit->mesh];
  std::uint32_t i0 = m.indices[3 * hit->triangle], i1 = m.indices[3 * hit->triangle + 1],
                i2 = m.indices[3 * hit->triangle + 2];
  float b1 = hit->u, b2 = hit->v, b0 = 1.0f - b1 - b2;
  SurfaceHit s;
  // Interpolating the vertices is more accurate than origin + t·direction.
  s.position = b0 * m.positions[i0] + b1 * m.positions[i1] + b2 * m.positions[i2];
  s.geometricNormal = glm::normalize(glm::cross(m.positions[i1] - m.positions[i0], m.positions[i2] - m.positions[i0]));
  s.shadingNormal = s.geometricNormal;
  if (!m.normals.empty()) {
    Vec3 n = b0 * m.normals[i0] + b1 * m.normals[i1] + b2 * m.normals[i2];
    float len = glm::length(n);
    if (len > 0.0f) s.shadingNormal = n / len;
    if (glm::dot(s.shadingNormal, s.geometricNormal) < 0.0f) s.shadingNormal = -s.shadingNormal;
  }
  s.uv = m.uvs.empty() ? Vec2(b1, b2) : b0 * m.uvs[i0] + b1 * m.uvs[i1] + b2 * m.uvs[i2];
  s.distance = hit->t;
  s.material = meshMaterial_[hit->mesh];
  s.light = lights_.lightOfMesh(hit->mesh);
  return s;
}

}  // namespace phosphor
