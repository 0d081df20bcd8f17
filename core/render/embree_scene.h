#pragma once
// Ray queries through Embree 3. embree_scene.cpp is the renderer's only
// translation unit that includes <embree3/rtcore.h> (the benchmark
// tools/ray_bench.cpp is the other): the device, the scene (one triangle
// geometry per mesh, geometry ID = mesh index, RTC_SCENE_FLAG_ROBUST), and
// per-thread rtcIntersect1 / rtcOccluded1.
//
// Self-intersection: callers offset ray origins along the geometric normal
// by the point's error bound (core/render/surface_point.h); tnear stays 0. Shadow
// rays also name the triangles at their two ends, which the occlusion query
// ignores (a context filter function): a triangle cannot block a segment
// that starts or ends on it.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/math.h"
#include "core/render/surface_point.h"
#include "core/render/triangle_mesh.h"

namespace phosphor {

class EmbreeDevice {
 public:
  // Throws std::runtime_error with Embree's message if the device fails.
  EmbreeDevice();
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  void* handle() const { return device_; }  // an RTCDevice

 private:
  void* device_ = nullptr;
};

struct RayHit {
  float t = 0.0f;
  std::uint32_t mesh = 0, triangle = 0;
  float u = 0.0f, v = 0.0f;  // barycentrics of vertices 1 and 2
};

class EmbreeScene {
 public:
  // Copies the geometry into Embree-owned buffers and commits the scene.
  explicit EmbreeScene(const std::vector<TriangleMesh>& meshes);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Closest hit with t in (0, tMax).
  std::optional<RayHit> intersect(const Vec3& origin, const Vec3& direction, float tMax) const;
  // Any hit with t in (0, tMax) on a triangle other than `ignoreA` and
  // `ignoreB`; t in units of |direction|, which need not be unit.
  bool occluded(const Vec3& origin, const Vec3& direction, float tMax, PrimitiveRef ignoreA,
                PrimitiveRef ignoreB) const;

  // The committed RTCScene, for a tool that queries Embree itself
  // (tools/ray_bench.cpp: packets and streams on the renderer's own scene).
  void* handle() const { return scene_; }

 private:
  EmbreeDevice device_;
  void* scene_ = nullptr;  // an RTCScene
};

// Embree's version, queried from the library at run time.
std::string embreeVersion();

// Embree wants flush-to-zero and denormals-are-zero in every thread that
// traces rays; call once per worker thread.
void enableFlushToZero();

}  // namespace phosphor
