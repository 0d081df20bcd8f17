#pragma once
// Turns a ShapeDesc into a world-space TriangleMesh: the built-in shapes are
// tessellated, OBJ files are read with tinyobjloader, and the shape's
// transform is applied (normals by the inverse transpose).
//
// Degenerate triangles (zero area, or a non-finite or out-of-range vertex
// index) are dropped and counted; a mesh that ends up empty, or a file that
// cannot be read, is an InputError naming the scene line.

#include <string>

#include "core/render/triangle_mesh.h"
#include "core/scene/scene_description.h"

namespace phosphor {

struct BuiltShape {
  TriangleMesh mesh;
  std::size_t droppedTriangles = 0;  // degenerate, removed
};

BuiltShape buildShape(const ShapeDesc& shape);

// The second half of buildShape: an object-space mesh to world space, with
// the degenerate triangles dropped. Throws if none is left.
BuiltShape placeMesh(TriangleMesh objectSpace, const ShapeDesc& shape);

// Tessellation of the curved built-ins: enough that the faceting is below a
// pixel in the default scenes; spheres carry smooth vertex normals.
inline constexpr int kDiskSegments = 96;
inline constexpr int kSphereRings = 64, kSphereSegments = 128;

}  // namespace phosphor
