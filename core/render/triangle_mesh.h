#pragma once
// A triangle mesh in world space: what every shape becomes before Embree
// sees it. Normals and uvs are per vertex and optional (empty when absent).

#include <cstdint>
#include <vector>

#include "core/math.h"
#include "core/render/surface_point.h"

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

// What every point of a triangle shares: its unit geometric normal (front
// counter-clockwise) and the error bound of a point interpolated on it
// (surface_point.h). Kept per triangle for hits and lamp samples, since a
// hit waited on the normalisation (perf).
struct TriangleFrame {
  Vec3 normal;
  float error;
};
inline TriangleFrame triangleFrame(const TriangleMesh& m, std::size_t t) {
  const Vec3 &v0 = m.positions[m.indices[3 * t]], &v1 = m.positions[m.indices[3 * t + 1]],
             &v2 = m.positions[m.indices[3 * t + 2]];
  return {glm::normalize(glm::cross(v1 - v0, v2 - v0)), interpolationError(v0, v1, v2)};
}
inline std::vector<TriangleFrame> triangleFrames(const TriangleMesh& m) {
  std::vector<TriangleFrame> frames(m.triangleCount());
  for (std::size_t t = 0; t < frames.size(); ++t) frames[t] = triangleFrame(m, t);
  return frames;
}

}  // namespace phosphor
