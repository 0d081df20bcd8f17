#pragma once
// A watcher of one camera path's first two vertices, which may take over
// the radiance reflected at the second: path reuse (integrators/reuse/,
// DESIGN.md §4) implements it. The tracer calls it once per vertex, at
// those two vertices only, never per lane; without one it calls nothing.

#include "core/math.h"
#include "core/render/shared/lane_spectrum.h"
#include "core/render/materials/material.h"
#include "core/render/scene.h"

namespace phosphor {

class PathObserver {
 public:
  // The primary vertex x: where the path first scatters (depth 0). wo is
  // unit, in world space, toward the camera.
  virtual void primary(const SurfaceHit& x, const Material& material, const Vec3& wo) = 0;

  // The secondary vertex y, reached by the BSDF sample at x, after the
  // emission at y went to the path's own estimate. nullptr: the path goes
  // on as usual. Otherwise every later contribution (the suffix) goes to
  // the returned spectrum instead: the tracer zeroes it, restarts the MIS
  // bookkeeping at y with the suffix's pdfs only (beta = pi = 1), and
  // zeroes it again, counting a non-finite sample, if it ends non-finite.
  virtual LaneSpectrum* secondary(const SurfaceHit& y, const Material& material) = 0;

 protected:
  ~PathObserver() = default;  // not owned through this interface
};

}  // namespace phosphor
