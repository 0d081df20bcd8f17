#include "irradiance_sensors.h"

namespace phosphor {

std::vector<Vec3> IrradianceGridDesc::points() const {
  Vec3 v = glm::normalize(glm::cross(normal, widthAxis));
  Vec3 u = glm::cross(v, normal);
  std::vector<Vec3> out;
  out.reserve(std::size_t(columns) * rows);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      float a = ((c + 0.5f) / columns - 0.5f) * width, b = ((r + 0.5f) / rows - 0.5f) * height;
      out.push_back(center + a * u + b * v);
    }
  return out;
}

}  // namespace phosphor
