#pragma once
// Points where rays start and end, with a bound on their floating-point
// error, so that a ray never hits the surface it leaves and a shadow ray
// never hits the surface it aims at (DESIGN.md §5a; PITFALLS.md, "Floating
// point at the ends of rays").
//
// Every surface point Phosphor computes is an interpolation of a
// triangle's vertices, p = b0·v0 + b1·v1 + b2·v2 with b0 = 1 − b1 − b2,
// evaluated in float. Whatever the barycentrics' own error, an affine
// combination of the vertices lies on the triangle's plane, so the
// distance of the computed p from that plane is the rounding of the sum
// alone: per component at most (γ3 + 2ε)·Σ|b_i|·m ≈ 5ε·m, with ε = 2⁻²⁴
// and m the largest vertex coordinate in magnitude; in length at most
// √3·5ε·m < 9ε·m (M. Pharr, W. Jakob, G. Humphreys, Physically Based
// Rendering, 4th ed., §6.8, derive the same kind of bound). `error` holds
// kErrorUlps·ε·m, seven times that, which also covers Embree's rounding of
// v − o in its own test for a ray that starts just off the plane.
//
// Scene::visible (scene.h) turns these bounds into a shadow ray that is
// correct at every scale: see the comment there.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/math.h"

namespace phosphor {

// A triangle of the scene: mesh index (Embree's geometry ID) and triangle.
struct PrimitiveRef {
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t mesh = kNone, triangle = kNone;
  bool valid() const { return mesh != kNone; }
};

struct SurfacePoint {
  Vec3 position{0.0f};
  // Unit; zero for a point with no surface (a point light, a sensor's
  // virtual receiver): nothing to push the ray off.
  Vec3 geometricNormal{0.0f};
  float error = 0.0f;      // bound on the distance of `position` from its surface
  PrimitiveRef primitive;  // the triangle it lies on, or none
};

inline constexpr float kErrorUlps = 64.0f;

inline float maxMagnitude(const Vec3& v) {
  return std::max(std::max(std::abs(v.x), std::abs(v.y)), std::abs(v.z));
}

// The error bound of a point interpolated on triangle (v0, v1, v2).
inline float interpolationError(const Vec3& v0, const Vec3& v1, const Vec3& v2) {
  float m = std::max(std::max(maxMagnitude(v0), maxMagnitude(v1)), maxMagnitude(v2));
  return kErrorUlps * std::numeric_limits<float>::epsilon() * 0.5f * m;
}

// The error bound given to a point that is exact in float but on no surface
// (a point light): its own coordinates' rounding scale, so that a surface
// passing through it (a point light resting on a floor) counts as at it.
inline float coordinateError(const Vec3& p) {
  return kErrorUlps * std::numeric_limits<float>::epsilon() * 0.5f * maxMagnitude(p);
}

// Where a ray leaving `from` toward `direction` starts: pushed off the
// surface along the geometric normal, to the side the ray goes, by the
// point's error bound. The ray then starts strictly on its side of the
// plane and cannot hit the triangle it leaves.
inline Vec3 offsetRayOrigin(const SurfacePoint& from, const Vec3& direction) {
  float side = glm::dot(direction, from.geometricNormal) >= 0.0f ? 1.0f : -1.0f;
  return from.position + (side * from.error) * from.geometricNormal;
}

}  // namespace phosphor
