#include "camera.h"

#include <cmath>

namespace phosphor {
namespace {

// Concentric mapping of the unit square to the unit disk (Shirley and
// Chiu 1997), area-preserving, for the lens.
Vec2 squareToDisk(const Vec2& u) {
  Vec2 o = 2.0f * u - Vec2(1.0f);
  if (o.x == 0.0f && o.y == 0.0f) return Vec2(0.0f);
  float r, theta;
  if (std::abs(o.x) > std::abs(o.y)) {
    r = o.x;
    theta = 0.25f * kPi * (o.y / o.x);
  } else {
    r = o.y;
    theta = 0.5f * kPi - 0.25f * kPi * (o.x / o.y);
  }
  return r * Vec2(std::cos(theta), std::sin(theta));
}

}  // namespace

Camera::Camera(const CameraDesc& d)
    : position_(d.position),
      tanHalfFovY_(std::tan(0.5f * d.fovDeg * kPi / 180.0f)),
      aspect_(float(d.width) / float(d.height)),
      width_(d.width),
      height_(d.height),
      thinLens_(d.type == CameraDesc::Type::kThinLens),
      apertureRadius_(d.apertureRadius),
      focusDistance_(d.focusDistance) {
  forward_ = glm::normalize(d.lookAt - d.position);
  right_ = glm::normalize(glm::cross(forward_, d.up));
  up_ = glm::cross(right_, forward_);
}

CameraRay Camera::generateRay(float px, float py, const Vec2& lensSample) const {
  // Film plane at distance 1: x right, y up (pixel rows grow downwards).
  float sx = (2.0f * px / float(width_) - 1.0f) * tanHalfFovY_ * aspect_;
  float sy = (1.0f - 2.0f * py / float(height_)) * tanHalfFovY_;
  Vec3 dir = glm::normalize(sx * right_ + sy * up_ + forward_);
  if (!thinLens_ || apertureRadius_ <= 0.0f) return {position_, dir};
  // Thin lens: every ray through the lens meets the pinhole ray on the plane
  // of focus.
  Vec3 focus = position_ + dir * (focusDistance_ / glm::dot(dir, forward_));
  Vec2 lens = apertureRadius_ * squareToDisk(lensSample);
  Vec3 origin = position_ + lens.x * right_ + lens.y * up_;
  return {origin, glm::normalize(focus - origin)};
}

}  // namespace phosphor
