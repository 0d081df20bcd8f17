#pragma once
// What path reuse (DESIGN.md §4) keeps of one pixel's camera path: its
// primary vertex x (a technique that samples secondary vertices) and its
// secondary vertex y with the suffix estimate of the radiance leaving y.
//
// Only diffuse vertices take part. A diffuse x samples directions by the
// cosine about its shading normal, independently of λ, so the area-measure
// pdf with which it would produce any y has a closed form (reuse_block.h).
// A diffuse y reflects the same radiance toward every direction on its
// side, so a suffix estimated for x_k serves any x_i that sees y from the
// same side, exactly. Glossy, specular and dispersive vertices do neither,
// and their pixels keep their own path (see reuse_integrator.h).

#include "core/math.h"
#include "core/render/shared/lane_spectrum.h"
#include "core/render/surface_point.h"
#include "integrators/path/path_observer.h"

namespace phosphor {

struct ReuseVertices {
  // x: a diffuse primary vertex whose BSDF sample was taken. When false the
  // pixel neither offers a technique nor receives reused samples.
  bool primary = false;
  // y: a diffuse secondary vertex reached by x's BSDF sample, whose suffix
  // was traced (depth permitting). When false, the pixel's own path went on
  // through y in the ordinary way and y is not offered to neighbours.
  bool secondary = false;

  Vec3 x{0.0f}, xShadingNormal{0.0f}, xGeometricNormal{0.0f};
  Vec3 xWo{0.0f};  // unit, from x toward the camera
  Vec2 xUv{0.0f};
  int xMaterial = -1;
  float xError = 0.0f;  // position error bounds and triangles, for connections
  float yError = 0.0f;  // between x and y (Scene::visible)
  PrimitiveRef xPrimitive, yPrimitive;

  Vec3 y{0.0f}, yShadingNormal{0.0f}, yGeometricNormal{0.0f};
  // Per lane, the radiance reflected at y toward x_k (emission at y
  // excluded: the pixel's own path counts it), in the MIS form of the path
  // tracer with the suffix's pdfs only: Σ_events f_j / Σ_{t,m} p_t(suffix | λ_m).
  // The prefix pdf is the same on every lane for a diffuse x, so it leaves
  // the wavelength weights unchanged.
  LaneSpectrum suffix{0.0};
};

// p(y_k | x_l), the area-measure pdf with which technique x_l's cosine
// sampling produces the sample's secondary vertex y_k, without visibility:
//   |cos θ_l| / π · |cos θ_y| / d²,
// and 0 when y_k is outside the hemisphere x_l samples (the side of its wo;
// shading and geometric normals agreeing, as the path tracer requires), or
// when x_l sees the other side of y_k than x_k did.
double reuseTechniquePdf(const ReuseVertices& technique, const ReuseVertices& sample);

// Fills one pixel's ReuseVertices while the path tracer traces its camera
// path: a diffuse x seen from its front (or two-sided), then a diffuse y
// that x's own technique covers, whose suffix it takes. Anything else
// leaves the path to go on as usual.
class ReuseRecorder final : public PathObserver {
 public:
  // Clears `vertices`: a path that records nothing takes no part.
  explicit ReuseRecorder(ReuseVertices& vertices) : v_(vertices) { v_ = ReuseVertices{}; }

  void primary(const SurfaceHit& x, const Material& material, const Vec3& wo) override;
  LaneSpectrum* secondary(const SurfaceHit& y, const Material& material) override;

 private:
  ReuseVertices& v_;
};

}  // namespace phosphor
