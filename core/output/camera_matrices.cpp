#include "core/output/camera_matrices.h"

#include <cmath>

namespace phosphor {
namespace {

using Mat = std::array<double, 16>;

Mat times(const Mat& a, const Mat& b) {
  Mat m{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 4; ++k) m[4 * r + c] += a[4 * r + k] * b[4 * k + c];
  return m;
}

Matrix44 toFloat(const Mat& m) {
  Matrix44 f;
  for (int i = 0; i < 16; ++i) f[i] = float(m[i]);
  return f;
}

}  // namespace

CameraMatrices cameraMatrices(const CameraDesc& d) {
  // The basis of Camera (core/render/camera.cpp), in double.
  glm::dvec3 eye(d.position), forward = glm::normalize(glm::dvec3(d.lookAt) - eye);
  glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(d.up)));
  glm::dvec3 up = glm::cross(right, forward);
  // Row-vector convention: the columns are the camera's axes, the last row
  // moves the eye to the origin.
  const Mat toCamera = {right.x, up.x, forward.x, 0.0,  //
                        right.y, up.y, forward.y, 0.0,  //
                        right.z, up.z, forward.z, 0.0,  //
                        -glm::dot(eye, right), -glm::dot(eye, up), -glm::dot(eye, forward), 1.0};
  // The film plane at z = 1 spans ±tan(fov/2)·aspect by ±tan(fov/2), as in
  // Camera::generateRay. With w = z: x_ndc = (1 + x / (z tanX)) / 2 and
  // y_ndc = (1 − y / (z tanY)) / 2 (rows grow downwards); z' / w = 1 / z.
  const double tanY = std::tan(0.5 * double(d.fovDeg) * 3.14159265358979323846 / 180.0);
  const double tanX = tanY * double(d.width) / double(d.height);
  const Mat projection = {0.5 / tanX, 0.0, 0.0, 0.0,   //
                          0.0, -0.5 / tanY, 0.0, 0.0,  //
                          0.5, 0.5, 0.0, 1.0,          //
                          0.0, 0.0, 1.0, 0.0};
  return {toFloat(toCamera), toFloat(times(toCamera, projection))};
}

}  // namespace phosphor
