#pragma once
// Pinhole and thin-lens cameras. A camera maps a film position (pixel plus
// an offset in [0,1)²) and a lens sample to a primary ray. Its importance is
// the same at every wavelength, so it cancels from every ratio of path pdfs
// across lanes (DESIGN.md §3) and the film weights each sample by 1.

#include "core/math.h"
#include "core/scene/scene_description.h"

namespace phosphor {

struct CameraRay {
  Vec3 origin, direction;  // direction unit length
};

class Camera {
 public:
  explicit Camera(const CameraDesc& desc);

  // (px, py) in pixels from the top-left corner of the full image.
  CameraRay generateRay(float px, float py, const Vec2& lensSample) const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  Vec3 position_, right_, up_, forward_;  // orthonormal camera basis
  float tanHalfFovY_, aspect_;
  int width_, height_;
  bool thinLens_;
  float apertureRadius_, focusDistance_;
};

}  // namespace phosphor
