#pragma once
// A triangle mesh in world space: what every shape becomes before Embree
// sees it. Normals and uvs are per vertex and optional (empty when absent).

#include <cstdint>
#include <vector>

#include "core/math.h"

namespace phosphor {

struct TriangleMesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;  // shading normals, unit; empty: use the geometric normal
  std::vector<Vec2> uvs;      // empty: barycentric uv
  std::vector<std::uint32_t> indices;  // three per triangle, counter-clockwise seen from the front

  std::size_t triangleCount() const { return indices.size() / 3; }
  float triangleArea(std::size_t t) const {
    const Vec3& a = positions[indices[3 * t]];
    return 0.5f * glm::length(glm::cross(positions[indices[3 * t + 1]] - a,
                                         positions[indices[3 * t + 2]] - a));
  }
};

}  // namespace phosphor
