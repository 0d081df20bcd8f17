#pragma once
// A TRANSFORM value of a scene file (docs/scene-format.md, "Transforms"),
// object to world:
//
//   {"translate": [x, y, z], "rotate": {"axis": [x, y, z], "angle": degrees},
//    "scale": s or [sx, sy, sz]}       applied scale, then rotate, then translate:
//                                      M = T · R · S
//   {"matrix": [16 numbers]}           row-major, affine (last row 0 0 0 1)
//   [A, B, C]                          A applied first: M = C · B · A
//
// A singular result is an error at the value's line.

#include "core/math.h"
#include "core/scene/params/param_set.h"

namespace phosphor {

Mat4 parseTransform(const ParamValue& value);

}  // namespace phosphor
