#include "reuse_vertices.h"

#include <cmath>

#include "core/render/sampling.h"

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

}  // namespace phosphor
