#include "validation/lambert_polygon.h"

#include <cmath>

namespace phosphor::validation {

namespace {
constexpr double kPiD = 3.14159265358979323846;
}

Polygon clipToHalfSpace(const Polygon& polygon, const DVec3& p, const DVec3& n) {
  Polygon out;
  const std::size_t k = polygon.size();
  for (std::size_t i = 0; i < k; ++i) {
    const DVec3& a = polygon[i];
    const DVec3& b = polygon[(i + 1) % k];
    double da = glm::dot(a - p, n), db = glm::dot(b - p, n);
    if (da >= 0.0) out.push_back(a);
    // The edge crosses the plane: keep the crossing point.
    if ((da >= 0.0) != (db >= 0.0)) out.push_back(a + (da / (da - db)) * (b - a));
  }
  return out;
}

double polygonIrradiance(const Polygon& polygon, const DVec3& p, const DVec3& n, double radiance) {
  Polygon clipped = clipToHalfSpace(polygon, p, n);
  if (clipped.size() < 3) return 0.0;
  double sum = 0.0;
  const std::size_t k = clipped.size();
  for (std::size_t i = 0; i < k; ++i) {
    DVec3 a = glm::normalize(clipped[i] - p), b = glm::normalize(clipped[(i + 1) % k] - p);
    DVec3 c = glm::cross(a, b);
    double s = glm::length(c);
    if (s == 0.0) continue;  // a degenerate edge (two equal clip points) subtends nothing
    double theta = std::atan2(s, glm::dot(a, b));
    sum += theta * glm::dot(n, c / s);
  }
  return 0.5 * radiance * std::abs(sum);
}

double oneSidedPolygonIrradiance(const Polygon& polygon, const DVec3& emitterNormal, const DVec3& p,
                                 const DVec3& n, double radiance) {
  if (!(glm::dot(p - polygon[0], emitterNormal) > 0.0)) return 0.0;
  return polygonIrradiance(polygon, p, n, radiance);
}

double parallelRectangleCornerFactor(double a, double b, double c) {
  double x = a / c, y = b / c, sx = std::sqrt(1.0 + x * x), sy = std::sqrt(1.0 + y * y);
  return (x / sx * std::atan(y / sx) + y / sy * std::atan(x / sy)) / (2.0 * kPiD);
}

double perpendicularRectangleCornerFactor(double a, double b, double c) {
  double s = std::sqrt(b * b + c * c);
  return (std::atan(a / c) - c / s * std::atan(a / s)) / (2.0 * kPiD);
}

double diskOnAxisIrradiance(double r, double h, double radiance) {
  return kPiD * radiance * r * r / (r * r + h * h);
}

}  // namespace phosphor::validation
