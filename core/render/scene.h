#pragma once
// The traceable scene, built once from a SceneDescription: world-space
// meshes in Embree, materials, lights with their exact power spectra and
// photometric scaling, the camera and the sensor. Separate from the editable
// description, as in Tungsten: nothing here is looked up by name.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/render/camera.h"
#include "core/render/embree_scene.h"
#include "core/render/lights.h"
#include "core/render/materials/material.h"
#include "core/render/surface_point.h"
#include "core/render/triangle_mesh.h"
#include "core/scene/scene_description.h"
#include "spectral/spectrum_catalog.h"

namespace phosphor {

// Everything the integrator needs at a ray hit.
struct SurfaceHit {
  Vec3 position{0.0f};
  Vec3 geometricNormal{0.0f};  // unit, front side as wound
  Vec3 shadingNormal{0.0f};    // unit, interpolated where the mesh has normals
  Vec2 uv{0.0f};
  float distance = 0.0f;
  int material = -1;  // index into materials(); -1 absorbs everything
  int light = -1;     // area light on this mesh, or -1
  float positionError = 0.0f;  // bound on |position − surface| (core/render/surface_point.h)
  PrimitiveRef primitive;      // the triangle hit

  SurfacePoint point() const { return {position, geometricNormal, positionError, primitive}; }
};

class Scene {
 public:
  // Throws InputError (scene file and line) for what only the built scene
  // shows: an emitting shape of zero area, an emission whose scaled peak
  // (flux_lm depends on the area) leaves the range the floats hold, a
  // material its model refuses. The emission values themselves were
  // checked once, by the parser (core/scene/emission_value.h). V(λ), for
  // photometric units, comes from `catalog` (the one the parser read).
  Scene(const SceneDescription& desc, const SpectrumCatalog& catalog);

  std::optional<SurfaceHit> intersect(const Vec3& origin, const Vec3& direction,
                                      float tMax = 3.0e38f) const;
  // Whether nothing lies on the open segment between two surface points
  // other than the surfaces they lie on; symmetric up to rounding.
  bool visible(const SurfacePoint& from, const SurfacePoint& to) const;

  const Camera& camera() const { return camera_; }
  const Sensor& sensor() const { return sensor_; }
  const LightSet& lights() const { return lights_; }
  // The light groups' names, index = LightSet::groupOf, in the order they
  // first appear among the lights as built: emitting shapes in file order,
  // then point lights, then spot lights. Lights without "group" are in
  // "default". Always at least one name.
  const std::vector<std::string>& lightGroups() const { return lightGroups_; }
  const std::vector<Material>& materials() const { return materials_; }
  const std::vector<TriangleMesh>& meshes() const { return meshes_; }
  const CameraDesc& cameraDesc() const { return cameraDesc_; }
  std::size_t droppedTriangles() const { return droppedTriangles_; }
  std::size_t triangleCount() const;

 private:
  std::vector<TriangleMesh> meshes_;
  std::vector<std::vector<TriangleFrame>> frames_;  // per mesh, per triangle
  std::vector<int> meshMaterial_;
  std::vector<Material> materials_;
  LightSet lights_;
  std::vector<std::string> lightGroups_;
  CameraDesc cameraDesc_;
  Camera camera_;
  Sensor sensor_;
  std::unique_ptr<EmbreeScene> embree_;
  std::size_t droppedTriangles_ = 0;
};

// The factor that turns an emission table into radiance (area lights) or
// intensity (point and spot lights) as the user asked: `amount` itself for
// radiometric units, or the value that makes the photometric quantity come
// out (K_m = 683.002 lm/W against V(λ)). `geometry` is the light's
// powerFactor (π A for a one-sided area, 4π for a point), needed for flux.
// `e` is as parseEmission checked it: the amount positive, the spectrum not
// zero and, for photometric units, of luminous content, the unit one the
// light can have. Nothing is checked again here.
double emissionScale(const EmissionDesc& e, double geometry, const SpectrumTable& photopic);

}  // namespace phosphor
