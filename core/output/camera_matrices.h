#pragma once
// The camera as OpenEXR's standard attributes describe it, so that a
// compositor (Nuke, Houdini) can place 3D elements over a render:
//
//   worldToCamera  world points to the camera's space: origin at the eye,
//                  +x right and +y up in the image, +z the viewing direction
//                  (left-handed, as RenderMan's camera space);
//   worldToNDC     world points to the display window's normalised device
//                  coordinates: (0, 0) its top-left corner, (1, 1) its
//                  bottom-right, after the division by w.
//
// Both are in Imath's convention (OpenEXR's M44f): a point is a row vector
// multiplied on the left, p' = p · M, so the translation is the last row.
// A thin lens has the pinhole's matrices (its rays meet them in focus).

#include <array>

#include "core/scene/scene_description.h"

namespace phosphor {

using Matrix44 = std::array<float, 16>;  // row-major, Imath's M44f layout

struct CameraMatrices {
  Matrix44 worldToCamera, worldToNDC;
};

CameraMatrices cameraMatrices(const CameraDesc& camera);

}  // namespace phosphor
