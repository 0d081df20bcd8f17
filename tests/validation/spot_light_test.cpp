// A spot light against its closed form E = I(θ) cos θ_r / d²: I(θ) = I₀
// inside falloff_start, 0 beyond cone_angle, and between them the smooth
// falloff, a smoothstep in cos θ, t = (cos θ − cos θ_cone)/(cos θ_start −
// cos θ_cone), I/I₀ = t²(3 − 2t) (the contract stated in core/render/lights.h;
// docs/scene-format.md says only "smooth falloff"). I₀ is the luminous
// intensity on the axis, so E is in lx. Receivers on the floor under the
// spot, in the ramp, tilted, outside the cone (exactly 0), at 1 mm, 1 m
// and 1 km; max_depth 1 and nothing else in the scene.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "render/render_test_scenes.h"
#include "validation/seed_statistics.h"

namespace phosphor::validation {
namespace {

constexpr double kPiD = 3.14159265358979323846;

double spotFalloff(double cosTheta, double coneDeg, double startDeg) {
  double cosCone = std::cos(coneDeg * kPiD / 180), cosStart = std::cos(startDeg * kPiD / 180);
  if (cosTheta >= cosStart) return 1.0;
  if (cosTheta <= cosCone) return 0.0;
  double t = (cosTheta - cosCone) / (cosStart - cosCone);
  return t * t * (3 - 2 * t);
}

TEST(SpotLightIrradiance, MatchesTheInverseSquareLawWithTheFalloff) {
  const double intensity = 1000.0, cone = 30.0, start = 20.0;
  const DVec3 axis = glm::normalize(DVec3(0.2, -1, 0.1));
  std::vector<Comparison> comparisons;
  for (double scale : {1e-3, 1.0, 1e3}) {
    SceneDescription d = test::emptyScene(8, Vec3(0, 0, 5), Vec3(0, 0, 0), 30.0f);
    SpotLightDesc spot;
    spot.position = Vec3(DVec3(0.3, 3, -0.2) * scale);
    spot.direction = Vec3(axis);
    spot.coneAngleDeg = float(cone);
    spot.falloffStartDeg = float(start);
    spot.emission = test::emission(SpectrumTable::constant(1.0, 300, 900, "flat"),
                                   EmissionUnit::kLuminousIntensity, intensity);
    d.spotLights.push_back(spot);
    // Receivers at angle θ off the axis, around it, on the plane y = 0 (the
    // floor) facing up, or tilted.
    const DVec3 s = glm::normalize(glm::cross(axis, DVec3(0, 0, 1))), t = glm::cross(axis, s);
    const double angles[] = {0, 5, 10, 15, 19.5, 20.5, 22, 24, 26, 28, 29.5, 31, 45};
    int k = 0;
    for (double a : angles)
      for (int tilted = 0; tilted < 2; ++tilted, ++k) {
        double th = a * kPiD / 180, phi = 2.399963229728653 * k;
        DVec3 dir = std::cos(th) * axis + std::sin(th) * (std::cos(phi) * s + std::sin(phi) * t);
        DVec3 from(DVec3(spot.position));
        double dist = -from.y / dir.y;  // to the floor
        DVec3 p = from + dist * dir;
        DVec3 n = tilted ? glm::normalize(DVec3(std::sin(phi), 1.5, std::cos(2 * phi))) : DVec3(0, 1, 0);
        d.sensors.points.push_back({tilted ? "tilted" : "floor", {}, Vec3(p), Vec3(n)});
      }
    std::vector<double> reference;
    for (const IrradiancePointDesc& r : d.sensors.points) {
      DVec3 p(r.position), n = glm::normalize(DVec3(r.normal)), from(DVec3(spot.position));
      DVec3 toSpot = from - p;
      double dist = glm::length(toSpot), cosR = glm::dot(n, toSpot) / dist;
      double cosTheta = glm::dot(glm::normalize(DVec3(spot.direction)), -toSpot / dist);
      reference.push_back(cosR > 0 ? intensity * spotFalloff(cosTheta, cone, start) * cosR / (dist * dist) : 0.0);
    }
    Scene scene(d, test::catalog());
    IrradianceOptions o;
    o.path.maxDepth = 1;
    o.sppOverride = 256;
    o.seed = 7000;
    std::vector<test::MeanEstimate> m = measureOverSeeds(scene, d, o, 16);
    for (std::size_t i = 0; i < m.size(); ++i)
      comparisons.push_back({"spot, scale " + std::to_string(scale) + ", " + std::to_string(angles[i / 2]) +
                                 "° off the axis, " + d.sensors.points[i].name,
                             m[i], reference[i]});
  }
  expectAgreement(comparisons, true);
}

}  // namespace
}  // namespace phosphor::validation
