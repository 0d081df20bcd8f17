#include "scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <limits>

#include "core/render/shape_builder.h"
#include "core/scene/emission_value.h"
#include "spectral/colorimetry.h"
#include "spectral/input_error.h"
#include "spectral/spectrum_catalog.h"
#include "spectral/spectrum_integral.h"

namespace phosphor {

double emissionScale(const EmissionDesc& e, double geometry, const SpectrumTable& photopic) {
  if (e.unit == EmissionUnit::kRadiometric) return e.amount;
  double luminous = kKm * integrateProduct(e.spectrum, photopic);  // per unit of table
  return e.unit == EmissionUnit::kLuminousFlux ? e.amount / (luminous * geometry) : e.amount / luminous;
}


namespace {

const char* emissionKey(EmissionUnit u) {
  switch (u) {
    case EmissionUnit::kLuminousFlux: return "flux_lm";
    case EmissionUnit::kLuminance: return "luminance";
    case EmissionUnit::kLuminousIntensity: return "intensity_cd";
    case EmissionUnit::kMultiplier: return "multiplier";
    default: return "scale";
  }
}

// The range check of core/scene/emission_value.h, with the light's geometry
// (flux_lm depends on its area), before anything renders.
// `peakGain` is what the table is multiplied by at most (a luminaire's
// peak candela).
SpectrumTable scaledEmission(const EmissionDesc& e, double scale, double powerFactor, SourceLocation where,
                             double peakGain = 1.0) {
  if (e.amountWhere.line > 0) where = e.amountWhere;
  SpectrumTable t = e.spectrum.scaled(scale);
  std::string why = emissionRangeError(emissionKey(e.unit), e.amount, t.maxValue() * peakGain, t.maxValue() * powerFactor);
  if (!why.empty()) throw InputError(where.file, where.line, why);
  return t;
}

LuminaireLight makeLuminaire(const Vec3& position, const LuminaireAim& aim, const EmissionDesc& e,
                             const SpectrumTable& photopic, const SourceLocation& where) {
  LuminaireLight l;
  l.position = position;
  Vec3 up = -aim.nadir;
  l.frame = {aim.c0, glm::cross(up, aim.c0), up};
  l.table = e.photometry->table;
  l.tableFlux = l.table->luminousFlux();
  double scale = emissionScale(e, l.tableFlux, photopic);
  l.intensity = scaledEmission(e, scale, l.tableFlux, where, l.table->peak().candela);
  return l;
}

// ∫ candela dω over the half of the sphere in front of the opening
// (local z < 0): a midpoint rule in (cos, azimuth). It sets only how often
// the light is chosen, never what it contributes, so 1e-3 is plenty.
double frontFlux(const PhotometricTable& table) {
  constexpr int kRings = 128, kSectors = 256;
  double sum = 0.0;
  for (int i = 0; i < kRings; ++i) {
    double z = -(i + 0.5) / kRings, r = std::sqrt(1.0 - z * z);
    for (int j = 0; j < kSectors; ++j) {
      double phi = 2.0 * kPi * (j + 0.5) / kSectors;
      sum += table.intensity({r * std::cos(phi), r * std::sin(phi), z});
    }
  }
  return sum * 2.0 * kPi / (double(kRings) * kSectors);
}

// A luminous opening: the shape's front normal is the nadir, its object
// x axis (made perpendicular) the C0 direction. The table is scaled as for
// the point luminaire (flux_lm is the file's whole flux), so that the two
// models have the same intensity; what the file sends behind the opening is
// not emitted.
void makeOpening(AreaLight& a, const TriangleMesh& mesh, const ShapeDesc& s, const SpectrumTable& photopic) {
  const EmissionDesc& e = *s.emission;
  const Vec3 &v0 = mesh.positions[mesh.indices[0]], &v1 = mesh.positions[mesh.indices[1]],
             &v2 = mesh.positions[mesh.indices[2]];
  Vec3 front = glm::normalize(glm::cross(v1 - v0, v2 - v0));  // the side that emits
  Vec3 x = Vec3(s.toWorld * glm::vec4(1, 0, 0, 0));
  x = glm::normalize(x - glm::dot(x, front) * front);
  Vec3 up = -front;
  a.frame = {x, glm::cross(up, x), up};
  a.table = e.photometry->table;
  a.frontFlux = frontFlux(*a.table);
  double wholeFlux = a.table->luminousFlux();
  if (!(a.frontFlux > 1e-6 * wholeFlux))
    throw InputError(s.where.file, s.where.line,
                     "the luminous opening emits nothing: its photometric file sends no light to the "
                     "opening's front side (check the shape's orientation or flip_normals)");
  double scale = emissionScale(e, wholeFlux, photopic);
  a.radiance = scaledEmission(e, scale, a.frontFlux, s.where, a.table->peak().candela / a.area);
}

}  // namespace

Scene::Scene(const SceneDescription& desc, const SpectrumCatalog& catalog)
    : cameraDesc_(desc.camera), camera_(desc.camera), sensor_(desc.sensor) {
  const SpectrumTable& photopic = catalog.photopic();

  for (const MaterialDesc& m : desc.materials) {
    try {
      materials_.push_back(makeMaterial(m));
    } catch (const std::invalid_argument& e) {
      throw InputError(m.where.file, m.where.line, "material '" + m.name + "': " + e.what());
    }
  }

  std::vector<Light> lights;
  std::vector<std::uint32_t> groups;  // parallel to lights
  lightGroups_ = lightGroupNames(desc);
  // Every light with its group, in one place so the two lists stay parallel.
  auto addLight = [&](Light light, const EmissionDesc& e) {
    lights.push_back(std::move(light));
    groups.push_back(static_cast<std::uint32_t>(std::find(lightGroups_.begin(), lightGroups_.end(), e.group) -
                                                lightGroups_.begin()));
  };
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
      if (s.emission->photometry) {
        makeOpening(a, meshes_.back(), s, photopic);
      } else {
        double factor = powerFactor(Light{a});
        double scale = emissionScale(*s.emission, factor, photopic);
        a.radiance = scaledEmission(*s.emission, scale, factor, s.where);
      }
      addLight(std::move(a), *s.emission);
    }
  }
  for (const PointLightDesc& p : desc.pointLights) {
    if (p.emission.photometry) {
      addLight(makeLuminaire(p.position, p.aim, p.emission, photopic, p.where), p.emission);
      continue;
    }
    PointLight l{p.position, {}};
    double factor = powerFactor(Light{l});
    double scale = emissionScale(p.emission, factor, photopic);
    l.intensity = scaledEmission(p.emission, scale, factor, p.where);
    addLight(std::move(l), p.emission);
  }
  for (const SpotLightDesc& s : desc.spotLights) {
    if (s.emission.photometry) {
      addLight(makeLuminaire(s.position, s.aim, s.emission, photopic, s.where), s.emission);
      continue;
    }
    SpotLight l;
    l.position = s.position;
    l.frame = Frame::fromNormal(glm::normalize(s.direction));
    l.cosCone = std::cos(s.coneAngleDeg * kPi / 180.0f);
    l.cosFalloffStart = std::cos(std::min(s.falloffStartDeg, s.coneAngleDeg) * kPi / 180.0f);
    double factor = powerFactor(Light{l});
    double scale = emissionScale(s.emission, factor, photopic);
    l.intensity = scaledEmission(s.emission, scale, factor, s.where);
    addLight(std::move(l), s.emission);
  }
  // One group: no per-light groups at all, so the hot path has nothing to look up.
  if (lightGroups_.size() == 1) groups.clear();
  lights_ = LightSet(std::move(lights), meshes_, std::move(groups));
  frames_.reserve(meshes_.size());
  for (const TriangleMesh& m : meshes_) frames_.push_back(triangleFrames(m));
  embree_ = std::make_unique<EmbreeScene>(meshes_);
}

std::size_t Scene::triangleCount() const {
  std::size_t n = 0;
  for (const TriangleMesh& m : meshes_) n += m.triangleCount();
  return n;
}

std::optional<SurfaceHit> Scene::intersect(const Vec3& origin, const Vec3& direction, float tMax) const {
  // One named result on every return, so that it is built in the caller's
  // storage: copying a SurfaceHit out stalled on its own narrow stores.
  std::optional<SurfaceHit> result;
  std::optional<RayHit> hit = embree_->intersect(origin, direction, tMax);
  if (!hit) return result;
  const TriangleMesh& m = meshes_[hit->mesh];
  std::uint32_t i0 = m.indices[3 * hit->triangle], i1 = m.indices[3 * hit->triangle + 1],
                i2 = m.indices[3 * hit->triangle + 2];
  float b1 = hit->u, b2 = hit->v, b0 = 1.0f - b1 - b2;
  SurfaceHit& s = result.emplace();
  // Interpolating the vertices is more accurate than origin + t·direction.
  s.position = b0 * m.positions[i0] + b1 * m.positions[i1] + b2 * m.positions[i2];
  const TriangleFrame& frame = frames_[hit->mesh][hit->triangle];
  s.geometricNormal = frame.normal;
  s.shadingNormal = s.geometricNormal;
  if (!m.normals.empty()) {
    Vec3 n = b0 * m.normals[i0] + b1 * m.normals[i1] + b2 * m.normals[i2];
    float len = glm::length(n);
    if (len > 0.0f) s.shadingNormal = n / len;
    if (glm::dot(s.shadingNormal, s.geometricNormal) < 0.0f) s.shadingNormal = -s.shadingNormal;
  }
  s.uv = m.uvs.empty() ? Vec2(b1, b2) : b0 * m.uvs[i0] + b1 * m.uvs[i1] + b2 * m.uvs[i2];
  s.positionError = frame.error;
  s.primitive = {hit->mesh, hit->triangle};
  s.distance = hit->t;
  s.material = meshMaterial_[hit->mesh];
  s.light = lights_.lightOfMesh(hit->mesh);
  return result;
}

// A shadow ray from `from` to `to`, correct by construction at every scale:
//
// - It starts off `from`'s surface by that point's error bound, so the
//   surface it leaves is behind it (offsetRayOrigin), and it is aimed at
//   `to` itself, direction d = to − o unnormalised, so that t = 1 is the
//   target and no float normalisation of d moves the end (a unit direction
//   times a t of a few metres misses the lamp by more than any fixed
//   epsilon: the fault of issue 14).
// - The triangles at both ends are ignored: a triangle cannot block a
//   segment that starts or ends on it.
// - It stops short of t = 1 by the band within which a surface is
//   indistinguishable from the target's own: another triangle coplanar with
//   the target, such as the neighbouring triangle of the same lamp when the
//   sampled point is within rounding of their shared edge, or a ceiling that
//   a lamp is mounted flush on. Along the ray that band is the points'
//   error bound (twice: the other surface's is not known, the target's
//   stands for it) and the rounding of d and of o + t·d (a few ε of the
//   coordinates), all across the target's plane and so divided by the
//   cosine there, plus a few ε of the length along the ray. Anything
//   farther in front than the band blocks the ray, so occluders are found
//   at every scale.
bool Scene::visible(const SurfacePoint& from, const SurfacePoint& to) const {
  Vec3 origin = offsetRayOrigin(from, to.position - from.position);
  Vec3 d = to.position - origin;
  float length = glm::length(d);
  if (!(length > 0.0f)) return true;
  constexpr float kEps = std::numeric_limits<float>::epsilon();
  float cosAtTarget = to.geometricNormal == Vec3(0.0f) ? 1.0f : std::abs(glm::dot(to.geometricNormal, d)) / length;
  float acrossPlane = 2.0f * to.error + 16.0f * kEps * (maxMagnitude(origin) + maxMagnitude(to.position));
  float band = acrossPlane / std::max(cosAtTarget, 1e-6f) + 16.0f * kEps * length;
  float tMax = 1.0f - band / length;
  // Endpoints within each other's error: nothing measurable lies between.
  if (!(tMax > 0.0f)) return true;
  return !embree_->occluded(origin, d, tMax, from.primitive, to.primitive);
}

}  // namespace phosphor
