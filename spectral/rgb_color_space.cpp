#include "rgb_color_space.h"

#include <cmath>
#include <stdexcept>

namespace phosphor {
namespace {

Vector3d xyzOf(const Chromaticity& c) { return {c.x / c.y, 1.0, (1.0 - c.x - c.y) / c.y}; }

}  // namespace

Vector3d multiply(const Matrix3d& m, const Vector3d& v) {
  Vector3d out{};
  for (int r = 0; r < 3; ++r) out[r] = m[r][0] * v[0] + m[r][1] * v[1] + m[r][2] * v[2];
  return out;
}

Matrix3d multiply(const Matrix3d& a, const Matrix3d& b) {
  Matrix3d out{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) out[r][c] += a[r][k] * b[k][c];
  return out;
}

Matrix3d inverse(const Matrix3d& m) {
  // The adjugate over the determinant.
  Matrix3d adj{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
      adj[r][c] = m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1];
    }
  double det = m[0][0] * adj[0][0] + m[0][1] * adj[1][0] + m[0][2] * adj[2][0];
  if (!(std::abs(det) > 0.0) || !std::isfinite(det))
    throw std::invalid_argument("singular 3x3 matrix");
  for (Vector3d& row : adj)
    for (double& v : row) v /= det;
  return adj;
}

Matrix3d rgbToXyzMatrix(const RgbPrimaries& p, const Chromaticity& white) {
  Vector3d r = xyzOf(p.red), g = xyzOf(p.green), b = xyzOf(p.blue);
  Matrix3d primaries{{{r[0], g[0], b[0]}, {r[1], g[1], b[1]}, {r[2], g[2], b[2]}}};
  Vector3d s = multiply(inverse(primaries), xyzOf(white));
  for (Vector3d& row : primaries)
    for (int c = 0; c < 3; ++c) row[c] *= s[c];
  return primaries;
}

Matrix3d xyzToRgbMatrix(const RgbPrimaries& p, const Chromaticity& white) {
  return inverse(rgbToXyzMatrix(p, white));
}

}  // namespace phosphor
