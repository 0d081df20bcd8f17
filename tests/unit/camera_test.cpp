// Cameras: the image centre looks along the view direction, the field of
// view spans the image height, and a thin lens focuses every lens sample of
// a pixel onto one point of the focal plane.

#include <gtest/gtest.h>

#include <cmath>

#include "core/render/camera.h"

namespace phosphor {
namespace {

CameraDesc desc() {
  CameraDesc d;
  d.position = {1, 2, 3};
  d.lookAt = {1, 2, -7};
  d.fovDeg = 60.0f;
  d.width = 200;
  d.height = 100;
  return d;
}

TEST(Camera, CentreRayLooksAtTheTarget) {
  Camera c(desc());
  CameraRay r = c.generateRay(100.0f, 50.0f, Vec2(0.5f));
  EXPECT_NEAR(r.direction.z, -1.0f, 1e-6f);
  EXPECT_EQ(r.origin, Vec3(1, 2, 3));
}

TEST(Camera, VerticalFieldOfViewSpansTheImageHeight) {
  Camera c(desc());
  // Top edge of the image, middle column: 30° above the axis, y up.
  CameraRay top = c.generateRay(100.0f, 0.0f, Vec2(0.5f));
  EXPECT_NEAR(std::asin(top.direction.y) * 180.0f / kPi, 30.0f, 1e-4f);
  // Left edge: tan(half horizontal fov) = aspect · tan(30°), x to the right.
  CameraRay left = c.generateRay(0.0f, 50.0f, Vec2(0.5f));
  EXPECT_NEAR(left.direction.x / -left.direction.z, -2.0f * std::tan(kPi / 6), 1e-5f);
}

TEST(Camera, ThinLensFocusesOnThePlaneOfFocus) {
  CameraDesc d = desc();
  d.type = CameraDesc::Type::kThinLens;
  d.apertureRadius = 0.5f;
  d.focusDistance = 4.0f;
  Camera c(d);
  Vec3 meet[3];
  int i = 0;
  for (Vec2 lens : {Vec2(0.1f, 0.2f), Vec2(0.9f, 0.4f), Vec2(0.5f, 0.95f)}) {
    CameraRay r = c.generateRay(37.0f, 81.0f, lens);
    float t = (4.0f) / -r.direction.z;  // to the plane z = 3 - 4
    meet[i++] = r.origin + t * r.direction;
  }
  EXPECT_NEAR(glm::length(meet[0] - meet[1]), 0.0f, 1e-4f);
  EXPECT_NEAR(glm::length(meet[0] - meet[2]), 0.0f, 1e-4f);
  EXPECT_NE(c.generateRay(37.0f, 81.0f, Vec2(0.1f, 0.2f)).origin, c.generateRay(37.0f, 81.0f, Vec2(0.9f)).origin);
}

}  // namespace
}  // namespace phosphor
