#include "embree_scene.h"

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <cstdio>
#include <algorithm>
#include <stdexcept>
#include <string>

namespace phosphor {
namespace {

void reportError(void* /*user*/, RTCError code, const char* message) {
  // Errors raised outside a call we check (for example during commit) are
  // fatal for correctness; surface them on stderr rather than lose them.
  if (code != RTC_ERROR_NONE) std::fprintf(stderr, "phosphor: Embree error %d: %s\n", code, message);
}

// An intersect context that carries the two triangles a shadow ray must
// ignore; Embree passes it back to the filter, which sees RTCIntersectContext
// as the first member (the extension Embree's API documents).
struct ShadowRayContext {
  RTCIntersectContext base;
  PrimitiveRef ignore[2];
};

void ignoreEndTriangles(const RTCFilterFunctionNArguments* args) {
  const auto* context = reinterpret_cast<const ShadowRayContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    unsigned geom = RTCHitN_geomID(args->hit, args->N, i), prim = RTCHitN_primID(args->hit, args->N, i);
    for (const PrimitiveRef& p : context->ignore)
      if (geom == p.mesh && prim == p.triangle) args->valid[i] = 0;
  }
}

}  // namespace

EmbreeDevice::EmbreeDevice() {
  RTCDevice device = rtcNewDevice(nullptr);
  if (!device) {
    RTCError code = rtcGetDeviceError(nullptr);
    throw std::runtime_error("cannot create the Embree device (error " + std::to_string(code) + ")");
  }
  rtcSetDeviceErrorFunction(device, reportError, nullptr);
  device_ = device;
}

EmbreeDevice::~EmbreeDevice() {
  if (device_) rtcReleaseDevice(static_cast<RTCDevice>(device_));
}

EmbreeScene::EmbreeScene(const std::vector<TriangleMesh>& meshes) {
  auto dev = static_cast<RTCDevice>(device_.handle());
  RTCScene scene = rtcNewScene(dev);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  for (std::size_t id = 0; id < meshes.size(); ++id) {
    const TriangleMesh& m = meshes[id];
    RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), m.positions.size()));
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      v[3 * i] = m.positions[i].x, v[3 * i + 1] = m.positions[i].y, v[3 * i + 2] = m.positions[i].z;
    }
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.triangleCount()));
    std::copy(m.indices.begin(), m.indices.end(), idx);
    rtcSetGeometryMask(g, 0xFFFFFFFFu);
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(scene, g, static_cast<unsigned>(id));
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(scene);
  if (RTCError e = rtcGetDeviceError(dev); e != RTC_ERROR_NONE)
    throw std::runtime_error("Embree could not build the scene (error " + std::to_string(e) + ")");
  scene_ = scene;
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(static_cast<RTCScene>(scene_));
}

std::optional<RayHit> EmbreeScene::intersect(const Vec3& o, const Vec3& d, float tMax) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = o.x, rh.ray.org_y = o.y, rh.ray.org_z = o.z;
  rh.ray.dir_x = d.x, rh.ray.dir_y = d.y, rh.ray.dir_z = d.z;
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = tMax;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;  // a zero mask hits nothing (PITFALLS.md)
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(static_cast<RTCScene>(scene_), &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return RayHit{rh.ray.tfar, rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v};
}

bool EmbreeScene::occluded(const Vec3& o, const Vec3& d, float tMax, PrimitiveRef ignoreA,
                           PrimitiveRef ignoreB) const {
  ShadowRayContext context;
  rtcInitIntersectContext(&context.base);
  context.base.filter = ignoreEndTriangles;
  context.ignore[0] = ignoreA;
  context.ignore[1] = ignoreB;
  RTCRay ray;
  ray.org_x = o.x, ray.org_y = o.y, ray.org_z = o.z;
  ray.dir_x = d.x, ray.dir_y = d.y, ray.dir_z = d.z;
  ray.tnear = 0.0f;
  ray.tfar = tMax;
  ray.time = 0.0f;
  ray.mask = 0xFFFFFFFFu;
  ray.id = 0;
  ray.flags = 0;
  rtcOccluded1(static_cast<RTCScene>(scene_), &context.base, &ray);
  return ray.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

std::string embreeVersion() {
  EmbreeDevice device;
  auto dev = static_cast<RTCDevice>(device.handle());
  long major = rtcGetDeviceProperty(dev, RTC_DEVICE_PROPERTY_VERSION_MAJOR);
  long minor = rtcGetDeviceProperty(dev, RTC_DEVICE_PROPERTY_VERSION_MINOR);
  long patch = rtcGetDeviceProperty(dev, RTC_DEVICE_PROPERTY_VERSION_PATCH);
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

void enableFlushToZero() {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

}  // namespace phosphor
