#include "reuse_vertices.h"

#include <cmath>
#include <variant>

#include "core/render/shared/sampling.h"

namespace phosphor {

double reuseTechniquePdf(const ReuseVertices& l, const ReuseVertices& k) {
  if (!l.primary || !k.secondary) return 0.0;
  Vec3 d = k.y - l.x;
  float d2 = glm::dot(d, d);
  if (!(d2 > 0.0f)) return 0.0;
  Vec3 w = d / std::sqrt(d2);
  // The hemisphere x_l samples: its wo's side of the shading normal (the
  // two-sided mirror of material.h), where the geometric normal agrees.
  float cosL = glm::dot(l.xShadingNormal, w);
  if (cosL * glm::dot(l.xShadingNormal, l.xWo) <= 0.0f) return 0.0;
  if ((glm::dot(l.xGeometricNormal, w) > 0.0f) != (cosL > 0.0f)) return 0.0;
  // The side of y_k whose reflected radiance the suffix estimated.
  Vec3 toOwner = k.x - k.y;
  if ((glm::dot(k.yGeometricNormal, w) < 0.0f) != (glm::dot(k.yGeometricNormal, toOwner) > 0.0f)) return 0.0;
  if ((glm::dot(k.yShadingNormal, w) < 0.0f) != (glm::dot(k.yShadingNormal, toOwner) > 0.0f)) return 0.0;
  double cosY = std::abs(double(glm::dot(k.yGeometricNormal, w)));
  return std::abs(double(cosL)) * kInvPiD * cosY / double(d2);
}

void ReuseRecorder::primary(const SurfaceHit& x, const Material& material, const Vec3& wo) {
  // Diffuse only; a fluorescent surface's re-emission shifts the tuple,
  // which a block shares (docs/fluorescence.md §2).
  if (!std::holds_alternative<DiffuseMaterial>(material.model()) || material.fluorescence()) return;
  if (!(glm::dot(wo, x.shadingNormal) > 0.0f || material.twoSided())) return;
  v_.primary = true;
  v_.x = x.position;
  v_.xShadingNormal = x.shadingNormal;
  v_.xGeometricNormal = x.geometricNormal;
  v_.xWo = wo;
  v_.xUv = x.uv;
  v_.xMaterial = x.material;
  v_.xError = x.positionError;
  v_.xPrimitive = x.primitive;
}

LaneSpectrum* ReuseRecorder::secondary(const SurfaceHit& y, const Material& material) {
  if (!v_.primary || !std::holds_alternative<DiffuseMaterial>(material.model()) || material.fluorescence())
    return nullptr;
  v_.y = y.position;
  v_.yShadingNormal = y.shadingNormal;
  v_.yGeometricNormal = y.geometricNormal;
  v_.yError = y.positionError;
  v_.yPrimitive = y.primitive;
  v_.secondary = true;
  // Offered only where x's own technique covers it (float rounding at
  // grazing angles aside, always): otherwise the path goes on as usual.
  if (reuseTechniquePdf(v_, v_) > 0.0) return &v_.suffix;
  v_.secondary = false;
  return nullptr;
}

}  // namespace phosphor
