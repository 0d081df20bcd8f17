#pragma once
// Direction algebra in the local shading frame (z = shading normal), in
// double precision: materials convert their float inputs once, work in
// double, and round the sampled direction back to float once. Directions
// point away from the surface and are unit length.

#include <cmath>
#include <optional>

#include "core/math.h"

namespace phosphor {

inline DVec3 toDouble(const Vec3& w) { return {w.x, w.y, w.z}; }
// The float direction normalised in double: float inputs are unit only to
// ~1e-7, which would otherwise break symmetries such as wo·h = wi·h.
inline DVec3 unitDouble(const Vec3& w) { return glm::normalize(toDouble(w)); }
inline Vec3 toFloat(const DVec3& w) {
  return {static_cast<float>(w.x), static_cast<float>(w.y), static_cast<float>(w.z)};
}

// The same direction seen from the other side of the surface (z mirrored).
inline Vec3 otherSide(const Vec3& w) { return {w.x, w.y, -w.z}; }
inline DVec3 otherSide(const DVec3& w) { return {w.x, w.y, -w.z}; }

// Mirror reflection of w about the unit normal m.
inline DVec3 reflect(const DVec3& w, const DVec3& m) { return 2.0 * glm::dot(w, m) * m - w; }

// Refraction of w (on the side m points into, w·m > 0) through the unit
// normal m by Snell's law, eta = n_transmitted / n_incident. The result
// points away from the surface on the other side; std::nullopt under total
// internal reflection.
inline std::optional<DVec3> refract(const DVec3& w, const DVec3& m, double eta) {
  double cosI = glm::dot(w, m);
  double sin2T = (1.0 - cosI * cosI) / (eta * eta);
  if (sin2T >= 1.0) return std::nullopt;
  double cosT = std::sqrt(1.0 - sin2T);
  return -w / eta + (cosI / eta - cosT) * m;
}

}  // namespace phosphor
