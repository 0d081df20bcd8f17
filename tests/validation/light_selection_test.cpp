// Direct irradiance from four lamps at once, a one-sided Lambertian
// rectangle, a point light, a spot light and a measured downlight (a type C
// table of constant candela over the lower half, none above), each with its
// own spectrum, against the sum of their closed forms: Lambert's polygon
// formula (validation/lambert_polygon.h) and I(θ) cos θ_r / d². With two to
// LightSet::kLightsSelectedByReach lights, the light sampled at a vertex is
// chosen by its power times its reach at the shading point (core/render/
// lights.h), and the reach is zero behind the rectangle, outside the
// spot's cone and above the downlight. A delta light's reach that is zero
// where it gives light, or a selection at an emitter hit that differs from
// the light sample's, is a bias under MIS; a wrong area-light reach is one
// only with light sampling alone (Technique::kNee), so the test runs both.
// The receivers sit where such errors would show: behind the rectangle
// (lit by the others only), above the downlight, in the spot's falloff
// ramp and outside its cone, beside the rectangle's rim, far from every
// lamp, at grazing angles to the walls, and in the rectangle's shadow of
// the point light. At 1 mm, 1 m and 1 km (the
// intensities scaled by the square of the scale, so every reading keeps its
// value). max_depth 1 is direct lighting, so the grey box only occludes.
//
// Statistics: validation/seed_statistics.h (independent runs, Student t,
// Bonferroni over every reading, family-wise 1e-3).

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "render/render_test_scenes.h"
#include "validation/grey_box.h"
#include "spectral/photometry/photometric_table.h"
#include "validation/lambert_polygon.h"
#include "validation/seed_statistics.h"

namespace phosphor::validation {
namespace {

constexpr double kPiD = 3.14159265358979323846;

// At scale 1 (metres). The rectangle: 0.5 m square centred at (0, 1, 0),
// facing −y. The box: x, z ∈ [−6, 6], y ∈ [−3, 1.5].
const DVec3 kPointLight(2.0, -0.5, 1.5), kSpotLight(-2.5, 0.8, -2.0);
const DVec3 kSpotAxis = glm::normalize(DVec3(0.3, -1.0, -0.2));
const DVec3 kDownlight(-3.0, 1.4, 3.0);  // in the default mounting: nadir −y
constexpr double kLuminance = 10000.0, kPointCd = 400.0, kSpotCd = 900.0, kCone = 35.0, kFalloffStart = 25.0;
constexpr double kDownlightCd = 700.0;

// γ from 0 to 90° in 10° steps, kDownlightCd at each, one C-plane: the
// same in every plane, and zero above the horizontal (outside the table).
std::shared_ptr<const PhotometricTable> downlightTable() {
  std::vector<double> v, cd;
  for (int g = 0; g <= 90; g += 10) v.push_back(g), cd.push_back(kDownlightCd);
  return std::make_shared<const PhotometricTable>(
      expandSymmetry(PhotometricType::C, PhotometricSymmetry::Axial, {0.0}, v, cd));
}

double spotFalloff(double cosTheta) {
  double cosCone = std::cos(kCone * kPiD / 180), cosStart = std::cos(kFalloffStart * kPiD / 180);
  if (cosTheta >= cosStart) return 1.0;
  if (cosTheta <= cosCone) return 0.0;
  double t = (cosTheta - cosCone) / (cosStart - cosCone);
  return t * t * (3 - 2 * t);
}

// Where the segment p → q crosses the rectangle's plane inside the
// rectangle (grown by `margin`), at scale 1.
bool crossesTheRectangle(const DVec3& p, const DVec3& q, double margin) {
  if ((p.y - 1.0) * (q.y - 1.0) >= 0.0) return false;
  double t = (1.0 - p.y) / (q.y - p.y);
  DVec3 x = p + t * (q - p);
  return std::abs(x.x) < 0.25 + margin && std::abs(x.z) < 0.25 + margin;
}

struct Receiver {
  std::string kind;
  DVec3 position, normal;  // at scale 1
};

// Where the ray from the spot at `degrees` off its axis meets the floor
// (1 mm above y = −3).
DVec3 onTheFloorOffTheSpotAxis(double degrees) {
  const DVec3 side = glm::normalize(glm::cross(kSpotAxis, DVec3(0, 0, 1)));
  const double a = degrees * kPiD / 180;
  const DVec3 dir = std::cos(a) * kSpotAxis + std::sin(a) * side;
  return kSpotLight + ((-2.999 - kSpotLight.y) / dir.y) * dir;
}

std::vector<Receiver> receivers() {
  const DVec3 up(0, 1, 0);
  std::vector<Receiver> r = {
      {"behind the rectangle, facing up", {0.1, 1.2, 0.05}, up},
      {"above the downlight, facing down", {-2.5, 1.45, 2.5}, -up},
      {"behind the rectangle, facing down", {-0.2, 1.3, 0.1}, -up},
      {"just behind the rectangle's plane, beside it", {0.6, 1.001, 0.0}, glm::normalize(DVec3(1, -1, 0))},
      {"under the rectangle, near", {0.0, 0.9, 0.0}, up},
      {"beside the rim, just below the plane", {0.1, 0.99, 0.35}, up},
      // On the line from the point light through the rectangle's centre.
      {"in the rectangle's shadow of the point light", {-0.4, 1.3, -0.3}, -up},
      {"floor under the rectangle", {0.2, -2.999, -0.3}, up},
      {"floor near the point light", {2.3, -2.999, 1.2}, up},
      {"floor in the cone", {-1.5, -2.999, -3.0}, up},
      {"floor in the spot's falloff ramp, 30° off its axis", onTheFloorOffTheSpotAxis(30.0), up},
      {"floor far from every lamp", {5.5, -2.999, -5.5}, up},
      {"wall, grazing", {5.999, -2.5, 0.0}, DVec3(-1, 0, 0)},
      {"wall, near the point light", {5.999, -0.5, 1.5}, DVec3(-1, 0, 0)},
      {"facing away from the rectangle", {1.0, -1.0, 1.0}, glm::normalize(DVec3(0.3, -1, 0.2))},
      {"tilted, between the lamps", {-0.5, -1.0, 0.0}, glm::normalize(DVec3(-1, 1, -0.5))},
      {"tilted, outside the cone", {3.0, 0.5, -4.0}, glm::normalize(DVec3(-1, 0.2, 0.8))},
  };
  return r;
}

struct Lit {
  SceneDescription scene;
  std::vector<double> reference;  // lx
};

Lit fourLamps(double scale) {
  Lit lit;
  SceneDescription& d = lit.scene;
  d = greyBoxScene(scale);
  const Mat4 s = glm::scale(Mat4(1.0f), Vec3(float(scale)));
  ShapeDesc lamp;
  lamp.geometry = RectangleShape{0.5f, 0.5f};
  // +z to −y (facing down), then up to y = 1.
  lamp.toWorld = s * glm::translate(Mat4(1.0f), Vec3(0, 1, 0)) * glm::rotate(Mat4(1.0f), 1.5707963f, Vec3(1, 0, 0));
  // Unlike spectra, so that each lane's selection probabilities differ.
  lamp.emission = test::emission(SpectrumTable({380, 780}, {1, 3}, "rising"), EmissionUnit::kLuminance, kLuminance);
  d.shapes.push_back(lamp);
  const double s2 = scale * scale;  // irradiance of a fixed intensity falls as 1 / scale²
  PointLightDesc point;
  point.position = Vec3(kPointLight * scale);
  point.emission = test::emission(SpectrumTable({380, 780}, {3, 1}, "falling"), EmissionUnit::kLuminousIntensity,
                                  kPointCd * s2);
  d.pointLights.push_back(point);
  SpotLightDesc spot;
  spot.position = Vec3(kSpotLight * scale);
  spot.direction = Vec3(kSpotAxis);
  spot.coneAngleDeg = float(kCone);
  spot.falloffStartDeg = float(kFalloffStart);
  spot.emission = test::emission(SpectrumTable::constant(1.0, 380, 780, "flat"), EmissionUnit::kLuminousIntensity,
                                 kSpotCd * s2);
  d.spotLights.push_back(spot);
  PointLightDesc downlight;
  downlight.position = Vec3(kDownlight * scale);
  downlight.emission = test::emission(SpectrumTable({380, 580, 780}, {1, 2, 1}, "peaked"), EmissionUnit::kMultiplier, s2);
  downlight.emission.photometry = PhotometryDesc{"downlight.ies", downlightTable()};
  d.pointLights.push_back(downlight);

  const Polygon rectangle = {{-0.25, 1, -0.25}, {0.25, 1, -0.25}, {0.25, 1, 0.25}, {-0.25, 1, 0.25}};
  for (const Receiver& r : receivers()) {
    IrradiancePointDesc p;
    p.name = r.kind;
    p.position = Vec3(r.position * scale);
    p.normal = glm::normalize(Vec3(r.normal));
    d.sensors.points.push_back(p);
    // At scale 1, in double, from the receiver as stated.
    const DVec3 n = glm::normalize(r.normal);
    double e = oneSidedPolygonIrradiance(rectangle, DVec3(0, -1, 0), r.position, n, kLuminance);
    auto delta = [&](const DVec3& light, double intensity) {
      // No receiver is within 2 cm of the rectangle's shadow edge, so the
      // float scene and this double geometry agree on what is shadowed.
      EXPECT_EQ(crossesTheRectangle(r.position, light, 0.02), crossesTheRectangle(r.position, light, -0.02))
          << r.kind;
      if (crossesTheRectangle(r.position, light, 0.0)) return 0.0;
      DVec3 to = light - r.position;
      double dist = glm::length(to), cosR = glm::dot(n, to) / dist;
      return cosR > 0 ? intensity * cosR / (dist * dist) : 0.0;
    };
    e += delta(kPointLight, kPointCd);
    const DVec3 fromSpot = glm::normalize(r.position - kSpotLight);
    e += delta(kSpotLight, kSpotCd * spotFalloff(glm::dot(kSpotAxis, fromSpot)));
    e += delta(kDownlight, r.position.y <= kDownlight.y ? kDownlightCd : 0.0);  // γ ≤ 90°
    lit.reference.push_back(e);
  }
  return lit;
}

TEST(LightSelectionByReach, FourLampsMatchTheSumOfTheirClosedForms) {
  std::vector<Comparison> comparisons;
  bool shadowed = false, culled = false, outsideCone = false, aboveDownlight = false, inTheRamp = false;
  for (const Receiver& r : receivers()) {
    const double falloff = spotFalloff(glm::dot(kSpotAxis, glm::normalize(r.position - kSpotLight)));
    inTheRamp = inTheRamp || (falloff > 0.05 && falloff < 0.95);
    outsideCone = outsideCone || falloff == 0.0;
    shadowed = shadowed || crossesTheRectangle(r.position, kPointLight, 0.0);
    culled = culled || r.position.y > 1.0;
    aboveDownlight = aboveDownlight || r.position.y > kDownlight.y;
  }
  ASSERT_TRUE(shadowed && culled && outsideCone && aboveDownlight && inTheRamp)
      << "the receivers no longer cover the cases the test is for";
  for (double scale : {1e-3, 1.0, 1e3}) {
    Lit lit = fourLamps(scale);
    Scene scene(lit.scene, test::catalog());
    ASSERT_TRUE(scene.lights().reachSelects());
    for (Technique technique : {Technique::kMis, Technique::kNee}) {
      IrradianceOptions o;
      o.path.maxDepth = 1;
      o.path.technique = technique;
      o.sppOverride = 8192;
      o.seed = 9100;
      std::vector<test::MeanEstimate> m = measureOverSeeds(scene, lit.scene, o, 16);
      for (std::size_t i = 0; i < m.size(); ++i) {
        // Two readings resolve 2 %. Beside the rim, just below its plane,
        // the rectangle is seen at grazing angles from close by and both
        // techniques are noisy (as in area_light_validation_test.cpp).
        // Behind the rectangle facing up, only the downlight's grazing
        // light arrives, and the reach (which does not know the receiver's
        // normal) picks the downlight for a few percent of the light samples.
        const std::string& kind = lit.scene.sensors.points[i].name;
        bool coarse = kind == "beside the rim, just below the plane" || kind == "behind the rectangle, facing up";
        comparisons.push_back({std::string(technique == Technique::kNee ? "light sampling alone" : "MIS") +
                                   ", scale " + std::to_string(scale) + ", " + kind,
                               m[i], lit.reference[i], 0.0, coarse ? 0.02 : kResolvedRelativeError});
      }
    }
  }
  expectAgreement(comparisons, true);
}

}  // namespace
}  // namespace phosphor::validation
