#pragma once
// The pixels a render covers: the camera's crop window, or the whole
// image. It is the film's extent and the EXR's data window; the image's
// full width × height is the EXR's display window.

#include <cstdint>

#include "core/scene/scene_description.h"

namespace phosphor {

// Pixels x0 ≤ x < x1, y0 ≤ y < y1 of the image, (0, 0) its top-left pixel.
struct PixelWindow {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  std::uint64_t pixels() const { return std::uint64_t(width()) * std::uint64_t(height()); }
  bool operator==(const PixelWindow&) const = default;
};

inline PixelWindow pixelWindow(const CameraDesc& cam) {
  if (cam.crop[2] > 0) return {cam.crop[0], cam.crop[1], cam.crop[2], cam.crop[3]};
  return {0, 0, cam.width, cam.height};
}

}  // namespace phosphor
