// The camera matrices of the EXR header (OpenEXR's worldToCamera and
// worldToNDC, row vectors on the left as in Imath): in closed form for a
// camera on the z axis, and for a tilted camera, every pixel centre's ray
// of the renderer's own camera lands on that pixel's NDC position.

#include <gtest/gtest.h>

#include <cmath>

#include "core/output/camera_matrices.h"
#include "core/render/camera.h"

namespace phosphor {
namespace {

std::array<double, 4> transformPoint(const Matrix44& m, const glm::dvec3& p) {
  std::array<double, 4> r{};
  const double v[4] = {p.x, p.y, p.z, 1.0};
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k) r[c] += v[k] * double(m[4 * k + c]);
  return r;
}

std::array<double, 2> ndc(const Matrix44& m, const glm::dvec3& p) {
  auto h = transformPoint(m, p);
  return {h[0] / h[3], h[1] / h[3]};
}

TEST(CameraMatrices, ClosedFormOnTheZAxis) {
  CameraDesc d;
  d.position = {0, 0, 5};
  d.lookAt = {0, 0, 0};
  d.up = {0, 1, 0};
  d.fovDeg = 40;
  d.width = 200;
  d.height = 100;
  CameraMatrices m = cameraMatrices(d);
  const double tanY = std::tan(20.0 * M_PI / 180.0), tanX = 2.0 * tanY;
  // Camera space: the eye at the origin, the scene's origin 5 ahead (+z).
  auto origin = transformPoint(m.worldToCamera, {0, 0, 0});
  EXPECT_NEAR(origin[0], 0.0, 1e-6);
  EXPECT_NEAR(origin[1], 0.0, 1e-6);
  EXPECT_NEAR(origin[2], 5.0, 1e-6);
  auto right = transformPoint(m.worldToCamera, {1, 2, 0});  // +x right, +y up
  EXPECT_NEAR(right[0], 1.0, 1e-6);
  EXPECT_NEAR(right[1], 2.0, 1e-6);
  // NDC: the centre, the right edge's middle, the top edge's middle, the
  // bottom-left corner, on the plane through the look-at point.
  struct Case {
    glm::dvec3 point;
    double x, y;
  };
  const Case cases[] = {
      {{0, 0, 0}, 0.5, 0.5},
      {{5 * tanX, 0, 0}, 1.0, 0.5},
      {{0, 5 * tanY, 0}, 0.5, 0.0},
      {{-5 * tanX, -5 * tanY, 0}, 0.0, 1.0},
      {{-10 * tanX, 0, -5}, 0.0, 0.5},  // twice as far, twice as wide
  };
  for (const Case& c : cases) {
    auto got = ndc(m.worldToNDC, c.point);
    EXPECT_NEAR(got[0], c.x, 1e-6) << c.point.x << " " << c.point.y << " " << c.point.z;
    EXPECT_NEAR(got[1], c.y, 1e-6) << c.point.x << " " << c.point.y << " " << c.point.z;
  }
}

TEST(CameraMatrices, EveryPixelsRayLandsOnItsPixel) {
  CameraDesc d;
  d.position = {278, 273, -800};
  d.lookAt = {300, 200, 0};
  d.up = {0.1f, 1, 0};
  d.fovDeg = 39.3f;
  d.width = 64;
  d.height = 48;
  Camera camera(d);
  CameraMatrices m = cameraMatrices(d);
  for (int y = 0; y < d.height; y += 7)
    for (int x = 0; x < d.width; x += 5) {
      CameraRay ray = camera.generateRay(float(x) + 0.5f, float(y) + 0.5f, Vec2(0.5f));
      glm::dvec3 p = glm::dvec3(ray.origin) + 700.0 * glm::dvec3(ray.direction);
      auto got = ndc(m.worldToNDC, p);
      EXPECT_NEAR(got[0] * d.width, x + 0.5, 2e-3) << x << ", " << y;
      EXPECT_NEAR(got[1] * d.height, y + 0.5, 2e-3) << x << ", " << y;
      const glm::dvec3 forward = glm::normalize(glm::dvec3(d.lookAt) - glm::dvec3(d.position));
      const double depth = 700.0 * glm::dot(glm::dvec3(ray.direction), forward);
      const std::array<double, 4> inCamera = transformPoint(m.worldToCamera, p);
      EXPECT_NEAR(inCamera[2], depth, 1e-2);
    }
}

}  // namespace
}  // namespace phosphor
