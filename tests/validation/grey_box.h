#pragma once
// The scene the lamp validations (area_light_validation_test.cpp,
// light_selection_test.cpp) put their lamps in: a grey box (diffuse 0.5,
// seen from inside) spanning x, z ∈ [−6, 6] and y ∈ [−3, 1.5] at scale 1,
// everything multiplied by `scale`. At max_depth 1 the walls only occlude.

#include "render/render_test_scenes.h"

namespace phosphor::validation {

inline SceneDescription greyBoxScene(double scale) {
  SceneDescription d = test::emptyScene(8, Vec3(0, 0, 3), Vec3(0, 0, 0), 30.0f);
  d.materials.push_back(test::diffuse("grey", SpectrumTable::constant(0.5, 300, 900, "grey")));
  ShapeDesc box;
  box.geometry = BoxShape{Vec3(12, 4.5, 12)};
  box.toWorld = glm::scale(Mat4(1.0f), Vec3(float(scale))) * glm::translate(Mat4(1.0f), Vec3(0, -0.75f, 0));
  box.flipNormals = true;
  box.material = 0;
  d.shapes.push_back(box);
  return d;
}

}  // namespace phosphor::validation
