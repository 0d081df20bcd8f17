#include "shape_builder.h"

#include <cmath>

#include "core/render/obj_mesh.h"
#include "spectral/input_error.h"

namespace phosphor {
namespace {

TriangleMesh rectangle(float w, float h) {
  TriangleMesh m;
  float x = 0.5f * w, y = 0.5f * h;
  m.positions = {{-x, -y, 0}, {x, -y, 0}, {x, y, 0}, {-x, y, 0}};
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

TriangleMesh box(const Vec3& size) {
  TriangleMesh m;
  Vec3 h = 0.5f * size;
  // Six faces, each with its own four vertices so that uvs stay per face:
  // outward normal n and an in-face axis s; t = n × s makes (s, t, n)
  // right-handed, so the corners below run counter-clockwise seen from outside.
  const Vec3 faces[6][2] = {{{1, 0, 0}, {0, 1, 0}},  {{-1, 0, 0}, {0, 1, 0}}, {{0, 1, 0}, {0, 0, 1}},
                            {{0, -1, 0}, {0, 0, 1}}, {{0, 0, 1}, {1, 0, 0}},  {{0, 0, -1}, {1, 0, 0}}};
  for (const auto& f : faces) {
    Vec3 n = f[0], s = f[1], t = glm::cross(n, s);
    auto base = static_cast<std::uint32_t>(m.positions.size());
    for (auto [i, j] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      m.positions.push_back(h * (n + float(i) * s + float(j) * t));
      m.uvs.push_back({0.5f * (i + 1), 0.5f * (j + 1)});
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return m;
}

TriangleMesh disk(float r) {
  TriangleMesh m;
  m.positions.push_back({0, 0, 0});
  m.uvs.push_back({0.5f, 0.5f});
  for (int i = 0; i < kDiskSegments; ++i) {
    float phi = 2.0f * kPi * i / kDiskSegments;
    m.positions.push_back({r * std::cos(phi), r * std::sin(phi), 0});
    m.uvs.push_back({0.5f + 0.5f * std::cos(phi), 0.5f + 0.5f * std::sin(phi)});
  }
  for (std::uint32_t i = 0; i < kDiskSegments; ++i)
    m.indices.insert(m.indices.end(), {0u, 1 + i, 1 + (i + 1) % kDiskSegments});
  return m;
}

TriangleMesh sphere(float r) {
  TriangleMesh m;
  for (int i = 0; i <= kSphereRings; ++i) {
    float theta = kPi * i / kSphereRings;
    // Exact poles, so that their zero-area triangles are exactly degenerate
    // (sin π is not 0 in float).
    bool pole = i == 0 || i == kSphereRings;
    float sinTheta = pole ? 0.0f : std::sin(theta), cosTheta = pole ? (i == 0 ? 1.0f : -1.0f) : std::cos(theta);
    for (int j = 0; j <= kSphereSegments; ++j) {
      float phi = 2.0f * kPi * j / kSphereSegments;
      Vec3 n(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
      m.positions.push_back(r * n);
      m.normals.push_back(n);
      m.uvs.push_back({float(j) / kSphereSegments, float(i) / kSphereRings});
    }
  }
  auto at = [](int i, int j) { return static_cast<std::uint32_t>(i * (kSphereSegments + 1) + j); };
  for (int i = 0; i < kSphereRings; ++i)
    for (int j = 0; j < kSphereSegments; ++j) {
      // Counter-clockwise seen from outside. At the poles one triangle of
      // each quad has zero area; it is not emitted, so that the degenerate-
      // triangle warning speaks only of the user's meshes.
      if (i + 1 < kSphereRings) m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      if (i > 0) m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

BuiltShape buildShape(const ShapeDesc& shape) {
  TriangleMesh objectSpace = std::visit(
      [&](const auto& g) -> TriangleMesh {
        using G = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<G, MeshFileShape>) return readObjMesh(g.file, shape.where);
        else if constexpr (std::is_same_v<G, RectangleShape>) return rectangle(g.width, g.height);
        else if constexpr (std::is_same_v<G, BoxShape>) return box(g.size);
        else if constexpr (std::is_same_v<G, DiskShape>) return disk(g.radius);
        else return sphere(g.radius);
      },
      shape.geometry);
  return placeMesh(std::move(objectSpace), shape);
}

BuiltShape placeMesh(TriangleMesh m, const ShapeDesc& shape) {
  // To world space.
  glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(shape.toWorld)));
  for (Vec3& p : m.positions) p = Vec3(shape.toWorld * Vec4(p, 1.0f));
  for (Vec3& n : m.normals) {
    n = normalMatrix * n;
    float len = glm::length(n);
    n = len > 0.0f ? n / len : n;
  }
  // A mirroring transform turns the winding inside out; flip_normals does too.
  bool mirror = glm::determinant(glm::mat3(shape.toWorld)) < 0.0f;
  if (mirror != shape.flipNormals) {
    for (std::size_t t = 0; t < m.triangleCount(); ++t) std::swap(m.indices[3 * t + 1], m.indices[3 * t + 2]);
  }
  if (shape.flipNormals)
    for (Vec3& n : m.normals) n = -n;

  // Drop degenerate triangles.
  BuiltShape out;
  std::vector<std::uint32_t> kept;
  kept.reserve(m.indices.size());
  for (std::size_t t = 0; t < m.triangleCount(); ++t) {
    const Vec3 &a = m.positions[m.indices[3 * t]], &b = m.positions[m.indices[3 * t + 1]],
               &c = m.positions[m.indices[3 * t + 2]];
    float area = m.triangleArea(t);
    if (!finite(a) || !finite(b) || !finite(c) || !(area > 0.0f) || !std::isfinite(area)) {
      ++out.droppedTriangles;
      continue;
    }
    kept.insert(kept.end(), {m.indices[3 * t], m.indices[3 * t + 1], m.indices[3 * t + 2]});
  }
  m.indices = std::move(kept);
  if (m.indices.empty())
    throw InputError(shape.where.file, shape.where.line,
                     "shape has no non-degenerate triangles (" + std::to_string(out.droppedTriangles) +
                         " dropped)");
  out.mesh = std::move(m);
  return out;
}

}  // namespace phosphor
