#pragma once
// An orthonormal shading frame around a unit normal, built without branches
// that lose precision (Duff et al., "Building an Orthonormal Basis,
// Revisited", JCGT 6(1), 2017). Local coordinates have z along the normal.

#include <cmath>

#include "core/math.h"

namespace phosphor {

struct Frame {
  Vec3 s, t, n;

  static Frame fromNormal(const Vec3& n) {
    float sign = std::copysign(1.0f, n.z);
    float a = -1.0f / (sign + n.z);
    float b = n.x * n.y * a;
    return {Vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x),
            Vec3(b, sign + n.y * n.y * a, -n.y), n};
  }
  Vec3 toLocal(const Vec3& w) const { return {glm::dot(w, s), glm::dot(w, t), glm::dot(w, n)}; }
  Vec3 toWorld(const Vec3& w) const { return w.x * s + w.y * t + w.z * n; }
};

}  // namespace phosphor
