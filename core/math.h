#pragma once
// The only header that includes GLM: vector types for geometry, in float for
// ray tracing (Embree's precision) and double where accumulation needs it.

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>  // translate, rotate, scale

namespace phosphor {

using Vec2 = glm::vec2;
using Vec3 = glm::vec3;
using Vec4 = glm::vec4;
using DVec3 = glm::dvec3;
using Mat4 = glm::mat4;  // column-major: m[column][row]

inline constexpr float kPi = 3.14159265358979323846f;

}  // namespace phosphor
