// libFuzzer target: the OBJ reader (number checks, tinyobjloader, corner
// unrolling) and the placement that drops degenerate triangles.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/render/obj_mesh.h"
#include "core/render/shape_builder.h"
#include "fuzz_expect.h"

using namespace phosphor;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  ShapeDesc shape;
  shape.where = {"fuzz.json", 1};
  fuzz::readExpectingOnlyInputErrors([&] {
    TriangleMesh objectSpace = parseObjMesh(text, "fuzz.obj", shape.where);
    std::size_t corners = objectSpace.positions.size();
    fuzz::expect(objectSpace.normals.empty() || objectSpace.normals.size() == corners,
                 "normals are per vertex or absent");
    fuzz::expect(objectSpace.uvs.empty() || objectSpace.uvs.size() == corners, "uvs are per vertex or absent");
    for (const Vec3& p : objectSpace.positions)
      fuzz::expect(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z),
                   "accepted positions are finite");

    BuiltShape built = placeMesh(std::move(objectSpace), shape);
    const TriangleMesh& m = built.mesh;
    fuzz::expect(!m.indices.empty() && m.indices.size() % 3 == 0, "whole triangles remain");
    for (std::uint32_t i : m.indices) fuzz::expect(i < m.positions.size(), "indices are in range");
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
      float area = m.triangleArea(t);
      fuzz::expect(std::isfinite(area) && area > 0.0f, "kept triangles have positive, finite area");
    }
    for (const Vec3& n : m.normals)
      fuzz::expect(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z), "normals are finite");
  });
  return 0;
}
