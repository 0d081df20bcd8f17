// Direct irradiance from a uniform Lambertian rectangle and disk against
// Lambert's polygon formula (validation/lambert_polygon.h), at receivers
// near the lamp, 3–10 lamp sizes away, 80–89° off its normal, on the floor
// of a box far from it, tilted (some cut by the lamp's plane), and behind
// it; the whole configuration at 1 mm, 1 m and 1 km (irradiance at a fixed
// luminance does not depend on scale). The disk is compared with the
// polygon Phosphor actually renders: kDiskSegments segments
// (core/render/shape_builder.h). max_depth 1 is direct lighting (the sensor's
// own vertex does next-event estimation and one BSDF sample; the vertex
// that sample reaches contributes only its emission: path_tracer.cpp), so
// the box's grey walls add nothing and only occlude.
//
// Also the box of issue 14 exactly as reported: 2 × 2 × 4 m, a 0.5 m
// panel facing down at y = 0.5, radiometric constant spectrum of scale 1,
// sensors 1 mm above the floor.
//
// Statistics: validation/seed_statistics.h (independent runs, Student t,
// Bonferroni over every reading of a test, family-wise 1e-3).

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/render/shape_builder.h"
#include "render/render_test_scenes.h"
#include "validation/grey_box.h"
#include "validation/lambert_polygon.h"
#include "validation/seed_statistics.h"

namespace phosphor::validation {
namespace {

using test::catalog;
constexpr double kPiD = 3.14159265358979323846;

DVec3 toDouble(const Vec3& v) { return DVec3(v.x, v.y, v.z); }

// The emitting polygon of a rectangle or disk shape in world space, and its
// front normal, from the documented object-space shapes (docs/scene-
// format.md: xy plane, centred, normal +z; a disk is a fan of
// kDiskSegments segments), transformed in double by the shape's matrix.
struct Emitter {
  Polygon polygon;
  DVec3 normal;
};

Emitter emitterOf(const ShapeDesc& s) {
  Polygon object;
  if (const auto* r = std::get_if<RectangleShape>(&s.geometry)) {
    double x = 0.5 * r->width, y = 0.5 * r->height;
    object = {{-x, -y, 0}, {x, -y, 0}, {x, y, 0}, {-x, y, 0}};
  } else {
    const double radius = std::get<DiskShape>(s.geometry).radius;
    for (int i = 0; i < kDiskSegments; ++i) {
      double phi = 2.0 * kPiD * i / kDiskSegments;
      object.push_back({radius * std::cos(phi), radius * std::sin(phi), 0.0});
    }
  }
  glm::dmat4 m(s.toWorld);
  Emitter e;
  for (const DVec3& p : object) e.polygon.push_back(DVec3(m * glm::dvec4(p, 1.0)));
  e.normal = glm::normalize(glm::transpose(glm::inverse(glm::dmat3(m))) * DVec3(0, 0, 1));
  if (s.flipNormals) e.normal = -e.normal;
  return e;
}

struct Receiver {
  std::string kind;
  DVec3 position, normal;  // at scale 1 (metres)
};

// The receivers around a lamp of size 0.5 m centred at (0, 1, 0) facing −y,
// inside the box x, z ∈ [−6, 6], y ∈ [−3, 1.5].
std::vector<Receiver> receiversAroundTheLamp() {
  const DVec3 centre(0, 1, 0), up(0, 1, 0);
  std::vector<Receiver> r;
  // Near: a few mm to half a lamp size below the lamp.
  for (double h : {0.005, 0.02, 0.1, 0.25}) r.push_back({"near centre", centre - h * up, up});
  for (double h : {0.01, 0.1}) r.push_back({"near corner", DVec3(0.25, 1 - h, 0.25), up});
  r.push_back({"near edge", DVec3(0.25, 0.95, 0), up});
  r.push_back({"near, beyond the edge", DVec3(0.4, 0.95, 0), up});
  r.push_back({"near, tilted 45°", DVec3(0, 0.9, 0), glm::normalize(DVec3(0, 1, 1))});
  r.push_back({"near, tilted 70°", DVec3(0.1, 0.95, -0.2), glm::normalize(DVec3(std::sin(1.22), std::cos(1.22), 0))});
  // Cut by the receiver's plane (the polygon is clipped): vertical receivers under the lamp.
  r.push_back({"straddling, under the centre", DVec3(0, 0.9, 0), DVec3(1, 0, 0)});
  r.push_back({"straddling, under an edge", DVec3(0.2, 0.97, 0.1), DVec3(0, 0, -1)});
  r.push_back({"straddling, tilted", DVec3(-0.1, 0.8, 0.05), glm::normalize(DVec3(1, 0.3, -0.5))});
  // Far: 3–10 lamp sizes (1.5–5 m), 0–60° off the normal, facing the lamp.
  const double far[][3] = {{1.5, 0, 0},   {2.5, 20, 30},  {3.5, 40, 100}, {5, 60, 200},  {1.5, 60, 45},
                           {2, 40, 160},  {3, 20, 250},   {3.9, 0, 0},    {4, 30, 300},  {4.5, 50, 80}};
  // Grazing: 80–89° off the normal, facing the lamp or facing up.
  const double grazing[][3] = {{1.5, 80, 10}, {2, 82, 70},  {3, 84, 130}, {4, 86, 190}, {5, 88, 250},
                               {1.5, 89, 310}, {3, 89, 20}, {5, 85, 90},  {2.5, 87, 150}, {4, 81, 220}};
  auto around = [&](double d, double thetaDeg, double phiDeg) {
    double t = thetaDeg * kPiD / 180, p = phiDeg * kPiD / 180;
    return centre + d * DVec3(std::sin(t) * std::cos(p), -std::cos(t), std::sin(t) * std::sin(p));
  };
  for (const auto& f : far) {
    DVec3 p = around(f[0], f[1], f[2]);
    r.push_back({"far, facing the lamp", p, glm::normalize(centre - p)});
  }
  for (int i = 0; i < 10; ++i) {
    DVec3 p = around(grazing[i][0], grazing[i][1], grazing[i][2]);
    if (i % 2) r.push_back({"grazing, facing up", p, up});
    else r.push_back({"grazing, facing the lamp", p, glm::normalize(centre - p)});
  }
  // On the floor (y = −3), 1 mm above it, facing up, up to 5.5 m out.
  const double floor[][2] = {{0, 0},  {1, 0.5},  {2, -1}, {-3, 1},  {3.5, 3.5},
                             {5.5, 0}, {0, -5.5}, {-4, -4}, {5, 5},  {-5.5, 2}};
  for (const auto& f : floor) r.push_back({"floor", DVec3(f[0], -3 + 0.001, f[1]), up});
  // Tilted, anywhere in the box, normals spread over the sphere (golden-
  // angle spiral) but turned toward the lamp's side so that each sees it.
  for (int i = 0; i < 10; ++i) {
    DVec3 p(-4.5 + 0.9 * i, -2.5 + 0.35 * i, 4.0 - 0.85 * i);
    double z = 1.0 - (2.0 * i + 1.0) / 10.0, phi = 2.399963229728653 * i, s = std::sqrt(1 - z * z);
    DVec3 n(s * std::cos(phi), z, s * std::sin(phi));
    DVec3 toLamp = glm::normalize(centre - p);
    if (glm::dot(n, toLamp) < 0.1) n = glm::normalize(n + 1.5 * toLamp);
    r.push_back({"tilted", p, n});
  }
  // Behind the lamp (it is one-sided): exactly nothing.
  r.push_back({"behind the lamp", DVec3(0.1, 1.2, 0), DVec3(0, -1, 0)});
  // Every receiver inside the box, so that nothing but the lamp's own
  // geometry decides what it sees.
  for (const Receiver& x : r)
    EXPECT_TRUE(std::abs(x.position.x) < 6 && std::abs(x.position.z) < 6 && x.position.y > -3 && x.position.y < 1.5)
        << x.kind << " at " << x.position.x << ", " << x.position.y << ", " << x.position.z;
  return r;
}

struct LampCase {
  std::string name;
  ShapeDesc lamp;  // at scale 1
};

// The box (grey, diffuse 0.5, seen from inside) scaled by `scale`, the
// lamp at `luminance` cd/m² (constant spectrum), and the receivers as
// sensor points; also returns the reference for each.
SceneDescription lampInABox(const LampCase& c, double scale, double luminance,
                            const std::vector<Receiver>& receivers, std::vector<double>& reference) {
  SceneDescription d = greyBoxScene(scale);
  const Mat4 s = glm::scale(Mat4(1.0f), Vec3(float(scale)));
  ShapeDesc lamp = c.lamp;
  lamp.toWorld = s * lamp.toWorld;
  lamp.emission = test::emission(SpectrumTable::constant(1.0, 300, 900, "flat"), EmissionUnit::kLuminance, luminance);
  d.shapes.push_back(lamp);
  Emitter e = emitterOf(lamp);
  reference.clear();
  for (const Receiver& r : receivers) {
    IrradiancePointDesc p;
    p.name = r.kind;
    p.position = Vec3(r.position * scale);
    p.normal = glm::normalize(Vec3(r.normal));
    d.sensors.points.push_back(p);
    // The reference at exactly the float point and normal Phosphor sees.
    reference.push_back(oneSidedPolygonIrradiance(e.polygon, e.normal, toDouble(p.position),
                                                  glm::normalize(toDouble(p.normal)), luminance));
  }
  return d;
}

LampCase rectangleLamp() {
  LampCase c{"rectangle 0.5 × 0.5 m", {}};
  c.lamp.geometry = RectangleShape{0.5f, 0.5f};
  // +z to −y (facing down), then up to y = 1.
  c.lamp.toWorld = glm::translate(Mat4(1.0f), Vec3(0, 1, 0)) * glm::rotate(Mat4(1.0f), 1.5707963f, Vec3(1, 0, 0));
  return c;
}

LampCase diskLamp() {
  LampCase c{"disk of radius 0.25 m", {}};
  c.lamp.geometry = DiskShape{0.25f};
  c.lamp.toWorld = glm::translate(Mat4(1.0f), Vec3(0, 1, 0)) * glm::rotate(Mat4(1.0f), 1.5707963f, Vec3(1, 0, 0));
  return c;
}

constexpr int kRuns = 16;

IrradianceOptions directOnly(int spp) {
  IrradianceOptions o;
  o.path.maxDepth = 1;
  o.sppOverride = spp;
  o.seed = 1000;
  return o;
}

void compareAroundTheLamp(const LampCase& c) {
  const double luminance = 10000.0;
  std::vector<Receiver> receivers = receiversAroundTheLamp();
  std::vector<Comparison> comparisons;
  // The receivers near the lamp (the first 13: the lamp fills much of
  // their hemisphere, and area sampling of it is noisy there) get eight
  // times the samples of the others (four resolved 1 % at the near corner
  // from one stratified sequence per run, not from two batches).
  const std::size_t nearCount = 13;
  const bool isDisk = std::holds_alternative<DiskShape>(c.lamp.geometry);
  for (double scale : {1e-3, 1.0, 1e3})
    for (bool near : {true, false}) {
      std::size_t first = near ? 0 : nearCount, last = near ? nearCount : receivers.size();
      std::vector<Receiver> group(receivers.begin() + first, receivers.begin() + last);
      std::vector<double> reference;
      SceneDescription d = lampInABox(c, scale, luminance, group, reference);
      Scene scene(d, test::catalog());
      std::vector<test::MeanEstimate> m = measureOverSeeds(scene, d, directOnly(near ? 8192 : 1024), kRuns);
      for (std::size_t i = 0; i < group.size(); ++i) {
        // Beside the lamp's rim, a few mm to cm below its plane, the lamp is
        // seen at grazing angles from close by and both techniques are
        // noisy: these resolve 2 %.
        bool rim = group[i].kind == "near, beyond the edge" || (group[i].kind == "near corner" && isDisk);
        comparisons.push_back({c.name + ", scale " + std::to_string(scale) + ", #" + std::to_string(first + i) +
                                   " " + group[i].kind,
                               m[i], reference[i], 0.0, rim ? 0.02 : kResolvedRelativeError});
      }
    }
  expectAgreement(comparisons, true);
}

TEST(AreaLightIrradiance, RectangleMatchesLambertsPolygonFormula) { compareAroundTheLamp(rectangleLamp()); }

TEST(AreaLightIrradiance, DiskMatchesLambertsPolygonFormulaOnItsTessellation) { compareAroundTheLamp(diskLamp()); }

// Issue 14's box: x, y ∈ [−1, 1], z ∈ [−1, 3], walls diffuse 0.5, the panel
// at y = 0.5 facing down, radiance 1 W·m⁻²·sr⁻¹·nm⁻¹ at every wavelength.
// The issue's closed forms for the last three sensors are 575, 1011 and
// 365 lx (measured 1.5, 5 and 0.6 lx before the shadow-ray fix).
TEST(AreaLightIrradiance, IssueFourteenBoxFloorSensors) {
  SceneDescription d = test::emptyScene(8, Vec3(0, 0, 3), Vec3(0, 0, 0), 30.0f);
  d.materials.push_back(test::diffuse("grey", SpectrumTable::constant(0.5, 300, 900, "grey")));
  ShapeDesc box;
  box.geometry = BoxShape{Vec3(2, 2, 4)};
  box.toWorld = glm::translate(Mat4(1.0f), Vec3(0, 0, 1));
  box.flipNormals = true;
  box.material = 0;
  d.shapes.push_back(box);
  ShapeDesc panel = rectangleLamp().lamp;
  panel.toWorld = glm::translate(Mat4(1.0f), Vec3(0, 0.5f, 0)) * glm::rotate(Mat4(1.0f), 1.5707963f, Vec3(1, 0, 0));
  panel.emission = test::emission(SpectrumTable::constant(1.0, 300, 900, "flat"), EmissionUnit::kRadiometric, 1.0);
  d.shapes.push_back(panel);
  const Vec3 sensors[] = {{0, -0.999f, -0.5f}, {0.9f, -0.999f, -0.9f}, {0, -0.999f, 1.0f},
                          {0, -0.999f, 2.5f},  {0.4f, -0.999f, 2.0f},  {0, -0.999f, 2.9f}};
  for (const Vec3& p : sensors) d.sensors.points.push_back({"floor", {}, p, Vec3(0, 1, 0)});

  // The luminance of the flat table: K_m ∫ V dλ (the trapezoid rule is exact
  // on V's piecewise-linear table; the flat table covers all of it).
  SpectrumTable v = catalog().loadSpectrum("V");
  double integralV = 0.0;
  for (std::size_t i = 1; i < v.wavelengths().size(); ++i)
    integralV += 0.5 * (v.values()[i] + v.values()[i - 1]) * (v.wavelengths()[i] - v.wavelengths()[i - 1]);
  const double luminance = 683.002 * integralV;
  Emitter e = emitterOf(panel);
  std::vector<double> reference;
  for (const Vec3& p : sensors)
    reference.push_back(oneSidedPolygonIrradiance(e.polygon, e.normal, toDouble(p), DVec3(0, 1, 0), luminance));
  // The issue's rounded values.
  EXPECT_NEAR(reference[3], 575.0, 0.5);
  EXPECT_NEAR(reference[4], 1011.0, 0.5);
  EXPECT_NEAR(reference[5], 365.0, 0.5);

  Scene scene(d, test::catalog());
  std::vector<test::MeanEstimate> m = measureOverSeeds(scene, d, directOnly(4096), kRuns);
  std::vector<Comparison> comparisons;
  for (std::size_t i = 0; i < reference.size(); ++i)
    comparisons.push_back({"issue 14 floor sensor " + std::to_string(i), m[i], reference[i]});
  expectAgreement(comparisons, true);
}

}  // namespace
}  // namespace phosphor::validation
