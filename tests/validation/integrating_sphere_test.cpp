// An integrating sphere: a closed sphere of radius R, diffuse reflectance ρ
// on the inside, with a small spherical lamp of luminous flux Φ at its
// centre, measured at receivers on the wall and inside, facing any way.
//
// The closed form. In a closed Lambertian enclosure whose radiosity B is
// the same everywhere, the radiance is B/π in every direction at every
// point, so any receiver reads E_ind = B from the walls, less what the
// lamp's silhouette hides: E_ind(x) = B (1 − s(x)), s(x) the configuration
// factor from x to the lamp (Howell's catalogue; computed with Lambert's
// polygon formula on the lamp's front-facing triangles). With the lamp at
// the centre the direct irradiance, and so B, is the same all over the
// wall. Energy balance fixes B: the walls absorb (1 − ρ) of what reaches
// them, the black lamp absorbs the fraction s̄ = (r/R)² of what the walls
// reflect, and together they absorb Φ:
//
//   E_wall (1 − ρ + ρ s̄) A = Φ,   B = ρ E_wall = ρ Φ / ((1 − ρ(1 − s̄)) A),
//
// with A the area of the tessellated wall (computed here, in double, from
// the documented 64 × 128 latitude-longitude grid; it is 0.05 % below
// 4πR²). For s̄ → 0 this is the textbook E_ind = ρ/(1 − ρ) · Φ/A (Goebel,
// "Generalized integrating-sphere theory", Appl. Opt. 6(1), 1967). The
// direct term E_d(x) is Lambert's formula over the lamp's triangles at
// the luminance Phosphor gives a flux: Φ / (π A_lamp).
//
// What the closed form leaves out, bounded in the tolerance: the lamp's
// facets make its direct irradiance on the wall vary by δ (measured here
// at the wall receivers), so B varies by at most that fraction and E_ind
// by at most δ·E_ind; the wall's smooth shading normals tilt its cosine by
// at most half a facet (π/128), a relative change below 3·10⁻⁴; s̄ is exact
// for a true sphere and first order in the lamp's tessellation.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/render/shape_builder.h"
#include "render/render_test_scenes.h"
#include "validation/lambert_polygon.h"
#include "validation/seed_statistics.h"

namespace phosphor::validation {
namespace {

constexpr double kPiD = 3.14159265358979323846;

// The triangles of a latitude-longitude sphere of radius r about c with
// kSphereRings × kSphereSegments cells (core/render/shape_builder.h), each cell a
// planar isosceles trapezoid (a triangle at the poles, where one side
// shrinks to the pole), outward-wound.
std::vector<Polygon> sphereCells(double r, const DVec3& c) {
  auto at = [&](int i, int j) {
    double theta = kPiD * i / kSphereRings, phi = 2 * kPiD * j / kSphereSegments;
    return c + r * DVec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  };
  std::vector<Polygon> cells;
  for (int i = 0; i < kSphereRings; ++i)
    for (int j = 0; j < kSphereSegments; ++j) {
      Polygon p;
      // Counter-clockwise seen from outside: down the meridian, along, up.
      p.push_back(at(i, j));
      if (i + 1 < kSphereRings) p.push_back(at(i + 1, j));
      p.push_back(at(i + 1, j + 1));
      if (i > 0) p.push_back(at(i, j + 1));
      cells.push_back(p);
    }
  return cells;
}

double polygonArea(const Polygon& p) {
  DVec3 s(0.0);
  for (std::size_t i = 1; i + 1 < p.size(); ++i) s += glm::cross(p[i] - p[0], p[i + 1] - p[0]);
  return 0.5 * glm::length(s);
}

DVec3 polygonNormal(const Polygon& p) {
  DVec3 s(0.0);
  for (std::size_t i = 1; i + 1 < p.size(); ++i) s += glm::cross(p[i] - p[0], p[i + 1] - p[0]);
  return glm::normalize(s);
}

// Σ over the lamp cells facing x of (P.1) with radiance L: for a convex
// lamp the front-facing cells tile its silhouette.
double lampIrradiance(const std::vector<Polygon>& lamp, const DVec3& x, const DVec3& n, double radiance) {
  double e = 0.0;
  for (const Polygon& cell : lamp) e += oneSidedPolygonIrradiance(cell, polygonNormal(cell), x, n, radiance);
  return e;
}

struct SphereCase {
  double radius;  // m
  double flux;    // lm
};

// With directOnly, max_depth 1 and the reference E_d alone (the walls only occlude).
void compareInsideTheSphere(const SphereCase& c, bool directOnly, std::vector<Comparison>& comparisons) {
  const double rho = 0.5, lampRadius = 0.02 * c.radius;
  SceneDescription d = test::emptyScene(8, Vec3(0, 0, 0), Vec3(0, 0, 1), 30.0f);
  d.materials.push_back(test::diffuse("wall", SpectrumTable::constant(rho, 300, 900, "wall")));
  ShapeDesc wall;
  wall.geometry = SphereShape{float(c.radius)};
  wall.material = 0;
  wall.flipNormals = true;
  d.shapes.push_back(wall);
  ShapeDesc lamp;
  lamp.geometry = SphereShape{float(lampRadius)};
  lamp.emission = test::emission(SpectrumTable::constant(1.0, 300, 900, "flat"), EmissionUnit::kLuminousFlux, c.flux);
  d.shapes.push_back(lamp);

  // Receivers: on the wall (1 % in from it, inside every facet), facing
  // the centre or tilted; and inside, facing anywhere.
  struct Receiver {
    std::string kind;
    DVec3 position, normal;
  };
  std::vector<Receiver> receivers;
  for (int i = 0; i < 7; ++i) {
    double z = 1.0 - (2.0 * i + 1.0) / 7.0, phi = 2.399963229728653 * i, s = std::sqrt(1 - z * z);
    DVec3 u(s * std::cos(phi), s * std::sin(phi), z);
    DVec3 n = -u;
    if (i % 3 == 1) n = glm::normalize(-u + DVec3(0.4, -0.3, 0.2));  // tilted, still facing inward
    receivers.push_back({i % 3 == 1 ? "wall, tilted" : "wall, facing the centre", 0.99 * c.radius * u, n});
  }
  for (int i = 0; i < 5; ++i) {
    double t = 0.15 + 0.175 * i;  // 0.15 R … 0.85 R from the centre
    DVec3 u = glm::normalize(DVec3(std::cos(1.7 * i + 0.3), std::sin(2.3 * i + 1.1), std::cos(0.9 * i + 2.0)));
    DVec3 n = glm::normalize(DVec3(std::sin(3.1 * i), std::cos(1.3 * i + 0.5), std::sin(0.7 * i + 1.9)));
    receivers.push_back({"inside", t * c.radius * u, n});
  }
  for (const Receiver& r : receivers)
    d.sensors.points.push_back({r.kind, {}, Vec3(r.position), glm::normalize(Vec3(r.normal))});

  // The reference.
  std::vector<Polygon> lampCells = sphereCells(lampRadius, DVec3(0));
  double wallArea = 0.0, lampArea = 0.0;
  for (const Polygon& p : sphereCells(c.radius, DVec3(0))) wallArea += polygonArea(p);
  for (const Polygon& p : lampCells) lampArea += polygonArea(p);
  EXPECT_NEAR(wallArea / (4 * kPiD * c.radius * c.radius), 1.0, 1e-3);
  const double luminance = c.flux / (kPiD * lampArea);
  const double sBar = (lampRadius / c.radius) * (lampRadius / c.radius);
  const double b = rho * c.flux / ((1 - rho * (1 - sBar)) * wallArea);
  std::vector<double> direct, blocked;
  double directMin = INFINITY, directMax = 0.0;
  for (const IrradiancePointDesc& p : d.sensors.points) {
    DVec3 x(p.position), n = glm::normalize(DVec3(p.normal));
    direct.push_back(lampIrradiance(lampCells, x, n, luminance));
    blocked.push_back(lampIrradiance(lampCells, x, n, 1.0 / kPiD));
    if (p.name == "wall, facing the centre") {
      // The same receiver at R, facing the centre: the direct term the wall itself gets.
      double e = lampIrradiance(lampCells, c.radius * glm::normalize(x), -glm::normalize(x), luminance);
      directMin = std::min(directMin, e);
      directMax = std::max(directMax, e);
    }
  }
  const double delta = (directMax - directMin) / directMin;
  EXPECT_LT(delta, 2e-3) << "the lamp's facets";
  EXPECT_NEAR(directMax * 4 * kPiD * c.radius * c.radius / c.flux, 1.0, 2e-3) << "E_d = Φ/(4πR²) at the wall";

  Scene scene(d, test::catalog());
  IrradianceOptions o;
  o.path.maxDepth = directOnly ? 1 : 64;
  // About 130 % noise per sample in the direct term alone (half the lamp's
  // area faces away, and the rest is seen at every angle): 32 runs.
  o.sppOverride = directOnly ? 2048 : 8192;
  o.seed = c.radius < 0.5 ? 3500 : 3000;  // independent streams for the two spheres
  std::vector<test::MeanEstimate> m = measureOverSeeds(scene, d, o, 32);
  for (std::size_t i = 0; i < receivers.size(); ++i) {
    double indirect = directOnly ? 0.0 : b * (1 - blocked[i]), total = direct[i] + indirect;
    if (total == 0.0) continue;
    comparisons.push_back({"sphere R = " + std::to_string(c.radius) + " m, #" + std::to_string(i) + " " +
                               receivers[i].kind + " (direct " + std::to_string(direct[i]) + " lx)",
                           m[i], total, (delta * indirect) / total + 3e-4});
  }
}

TEST(IntegratingSphere, IndirectIrradianceIsRhoOverOneMinusRhoTimesFluxOverArea) {
  std::vector<Comparison> comparisons;
  // One sphere: the same seeds in a scaled sphere give the same relative
  // errors (the direct test below covers the 5 cm sphere), and a receiver
  // that sees only the walls needs 250 000 paths to resolve 1 %.
  compareInsideTheSphere({1.0, 1000.0}, false, comparisons);
  expectAgreement(comparisons, true);
}

// The direct term alone (max_depth 1): Lambert's formula over the lamp's
// facets, without the closed form's approximations.
TEST(IntegratingSphere, DirectIrradianceFromTheTessellatedLamp) {
  std::vector<Comparison> comparisons;
  compareInsideTheSphere({1.0, 1000.0}, true, comparisons);
  compareInsideTheSphere({0.05, 10.0}, true, comparisons);
  expectAgreement(comparisons, true);
}

}  // namespace
}  // namespace phosphor::validation
