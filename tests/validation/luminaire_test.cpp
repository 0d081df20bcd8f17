// Measured luminaires (core/render/lights.h LuminaireLight) against closed
// forms: a photometric table I(ω) in candela at a point gives
// E = I(ω) cos θ_r / d² at a receiver. Receivers under the luminaire, off
// its axis, tilted and at grazing angles, at 1 mm, 1 m and 1 km. The
// frame is checked with a table that differs by C-plane, in the default
// mounting and aimed sideways, against frames built here from the
// documented convention (docs/scene-format.md, "Measured luminaires").
// The cosine file is also compared with the Lambertian disk whose far
// field it is, which shows the five-times rule. max_depth 1 and nothing
// else in the scene.
//
// Statistics: validation/seed_statistics.h.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "core/render/shape_builder.h"
#include "render/render_test_scenes.h"
#include "spectral/photometry/photometric_file.h"
#include "validation/lambert_polygon.h"
#include "validation/seed_statistics.h"

namespace phosphor::validation {
namespace {

constexpr double kPiD = 3.14159265358979323846;
constexpr double kDeg = kPiD / 180.0;

// An IES LM-63-2002 file of constant intensity, through the real reader.
std::shared_ptr<const PhotometricTable> isotropicIes(double candela) {
  std::string text = "IESNA:LM-63-2002\n[TEST] isotropic\nTILT=NONE\n1 -1 1 19 1 1 2 0 0 0\n1 1 0\n";
  for (int g = 0; g <= 180; g += 10) text += std::to_string(g) + " ";
  text += "\n0\n";
  for (int g = 0; g <= 180; g += 10) text += std::to_string(candela) + " ";
  text += "\n";
  return std::make_shared<const PhotometricTable>(parseIesFile(text, "isotropic.ies").table);
}

// A type C table sampled from f(C, γ) (degrees) every `step` degrees, all
// C-planes given.
template <class F>
std::shared_ptr<const PhotometricTable> typeCTable(double step, F f) {
  std::vector<double> h, v, cd;
  for (double c = 0; c < 360 - 1e-9; c += step) h.push_back(c);
  for (double g = 0; g <= 180 + 1e-9; g += step) v.push_back(g);
  for (double c : h)
    for (double g : v) cd.push_back(f(c, g));
  return std::make_shared<const PhotometricTable>(
      expandSymmetry(PhotometricType::C, PhotometricSymmetry::None, h, v, cd));
}

PointLightDesc luminaire(Vec3 position, std::shared_ptr<const PhotometricTable> table, EmissionUnit unit,
                         double amount) {
  PointLightDesc p;
  p.position = position;
  p.emission = test::emission(SpectrumTable::constant(1.0, 300, 900, "flat"), unit, amount);
  p.emission.photometry = PhotometryDesc{"test.ies", std::move(table)};
  return p;
}

IrradianceOptions directOnly(int spp, std::uint64_t seed) {
  IrradianceOptions o;
  o.path.maxDepth = 1;
  o.sppOverride = spp;
  o.seed = seed;
  return o;
}

// The luminaire's local frame as the docs define it: z = −nadir, x = C0,
// y = z × x; a world direction leaving it has γ = acos(−z), C = atan2(y, x).
struct LocalFrame {
  DVec3 x, y, z;
  void angles(DVec3 w, double& cDeg, double& gammaDeg) const {
    w = glm::normalize(w);
    gammaDeg = std::acos(std::clamp(-glm::dot(w, z), -1.0, 1.0)) / kDeg;
    double c = std::atan2(glm::dot(w, y), glm::dot(w, x)) / kDeg;
    cDeg = c < 0 ? c + 360 : c;
  }
};

// The closed form of every receiver of `d` for a luminaire at `from`.
template <class F>
std::vector<double> inverseSquare(const SceneDescription& d, DVec3 from, const LocalFrame& frame, F candela) {
  std::vector<double> out;
  for (const IrradiancePointDesc& r : d.sensors.points) {
    DVec3 p(r.position), n = glm::normalize(DVec3(r.normal));
    DVec3 toLight = from - p;
    double dist = glm::length(toLight), cosR = glm::dot(n, toLight) / dist;
    double c, g;
    frame.angles(-toLight, c, g);
    out.push_back(cosR > 0 ? candela(c, g) * cosR / (dist * dist) : 0.0);
  }
  return out;
}

TEST(LuminaireIrradiance, IsotropicFileFollowsTheInverseSquareAndCosineLaws) {
  // 1000 cd at 2 m: 250 lx straight below; the check.
  std::vector<Comparison> comparisons;
  for (double scale : {1e-3, 1.0, 1e3}) {
    SceneDescription d = test::emptyScene(8, Vec3(0, 0, 5), Vec3(0, 0, 0), 30.0f);
    Vec3 at(0, float(2 * scale), 0);
    d.pointLights.push_back(luminaire(at, isotropicIes(1000), EmissionUnit::kMultiplier, 1.0));
    const double tilts[] = {0, 30, 60, 80, 89};
    for (double t : tilts)
      d.sensors.points.push_back({"tilted " + std::to_string(int(t)), {}, Vec3(0),
                                  Vec3(float(std::sin(t * kDeg)), float(std::cos(t * kDeg)), 0)});
    d.sensors.points.push_back({"off the axis", {}, Vec3(DVec3(1.5, 0, -0.7) * scale), Vec3(0, 1, 0)});
    d.sensors.points.push_back({"behind", {}, Vec3(0), Vec3(0, -1, 0)});
    Scene scene(d, test::catalog());
    std::vector<double> ref = inverseSquare(d, DVec3(at), {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
                                            [](double, double) { return 1000.0; });
    if (scale == 1.0) {
      EXPECT_NEAR(ref[0], 250.0, 1e-9);
    }
    std::vector<test::MeanEstimate> m = measureOverSeeds(scene, d, directOnly(256, 100), 16);
    for (std::size_t i = 0; i < m.size(); ++i)
      comparisons.push_back({"isotropic 1000 cd, scale " + std::to_string(scale) + ", " + d.sensors.points[i].name,
                             m[i], ref[i]});
  }
  expectAgreement(comparisons, true);
}

TEST(LuminaireIrradiance, FluxAndMultiplierRescaleTheFile) {
  // flux_lm = 2π · 1000 lm is half the file's 4π · 1000: 500 cd, 125 lx at 2 m.
  std::vector<Comparison> comparisons;
  for (auto [unit, amount, candela] : {std::tuple{EmissionUnit::kLuminousFlux, 2000 * kPiD, 500.0},
                                       std::tuple{EmissionUnit::kMultiplier, 0.25, 250.0}}) {
    SceneDescription d = test::emptyScene(8, Vec3(0, 0, 5), Vec3(0, 0, 0), 30.0f);
    d.pointLights.push_back(luminaire(Vec3(0, 2, 0), isotropicIes(1000), unit, amount));
    d.sensors.points.push_back({"floor", {}, Vec3(0), Vec3(0, 1, 0)});
    Scene scene(d, test::catalog());
    EXPECT_NEAR(scene.lights().power(0, 555.0) / scene.lights().emissionTable(0).eval(555.0),
                4 * kPiD * 1000, 1e-6 * 4 * kPiD * 1000);
    std::vector<test::MeanEstimate> m = measureOverSeeds(scene, d, directOnly(256, 200), 16);
    comparisons.push_back({"rescaled to " + std::to_string(candela) + " cd", m[0], candela / 4});
  }
  expectAgreement(comparisons, true);
}

// I = 1000 (1 + 0.6 sin²γ cos C) + 300 sin γ sin(C) (C0 is bright, C180 dim, C90 brighter than C270).
double asymmetric(double c, double g) {
  double s = std::sin(g * kDeg);
  return 1000 * (1 + 0.6 * s * s * std::cos(c * kDeg)) + 300 * s * std::max(0.0, std::sin(c * kDeg));
}

TEST(LuminaireIrradiance, TheFrameFollowsTheDocumentedAxes) {
  std::vector<Comparison> comparisons;
  auto table = typeCTable(1.0, asymmetric);
  struct Mounting {
    const char* name;
    Vec3 nadir, c0;  // as given in the scene
    LocalFrame frame;
  };
  // Default: nadir −y, C0 +x, so local y = z × x = (+y) × (+x) = −z.
  // Aimed at +x (a wall washer) with C0 towards +y: z = −x, x = +y, y = z × x = −z.
  const Mounting mountings[] = {
      {"hanging (default)", {0, -1, 0}, {1, 0, 0}, {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}},
      {"aimed along +x, C0 up", {1, 0, 0}, {0, 1, 0}, {{0, 1, 0}, {0, 0, -1}, {-1, 0, 0}}},
  };
  for (const Mounting& mount : mountings) {
    SceneDescription d = test::emptyScene(8, Vec3(0, 0, 5), Vec3(0, 0, 0), 30.0f);
    PointLightDesc p = luminaire(Vec3(0, 0, 0), table, EmissionUnit::kMultiplier, 1.0);
    p.aim = {mount.nadir, mount.c0};
    d.pointLights.push_back(p);
    // Receivers on a sphere of radius 2 around it, facing it, and some tilted.
    for (int k = 0; k < 24; ++k) {
      double z = 1 - (k + 0.5) / 12.0, r = std::sqrt(1 - z * z), phi = 2.399963229728653 * k;
      DVec3 w(r * std::cos(phi), z, r * std::sin(phi));
      DVec3 n = k % 3 ? -w : glm::normalize(-w + DVec3(0.3, 0.2, -0.4));
      d.sensors.points.push_back({"receiver " + std::to_string(k), {}, Vec3(2.0 * w), Vec3(n)});
    }
    Scene scene(d, test::catalog());
    std::vector<double> ref = inverseSquare(d, DVec3(0), mount.frame, asymmetric);
    std::vector<test::MeanEstimate> m = measureOverSeeds(scene, d, directOnly(128, 300), 16);
    for (std::size_t i = 0; i < m.size(); ++i)
      // The 1° table is bilinear: within 1e-3 of the formula (its h²/8 bound
      // on the curvature of 1000·0.6·sin² and 300 sin).
      comparisons.push_back({std::string(mount.name) + ", " + d.sensors.points[i].name, m[i], ref[i], 1e-3});
  }
  expectAgreement(comparisons, true);
}

TEST(LuminaireIrradiance, CosineFileIsTheFarFieldOfALambertianDisk) {
  // A disk of radius r and luminance L facing down has I(γ) = L A cos γ,
  // A its (tessellated) area. The file: that intensity on a 1° grid.
  const double r = 0.1, L = 20000.0;
  const double area = 0.5 * kDiskSegments * r * r * std::sin(2 * kPiD / kDiskSegments);
  const double i0 = L * area;
  auto table = typeCTable(1.0, [&](double, double g) { return g <= 90 ? i0 * std::cos(g * kDeg) : 0.0; });
  // The flat table's luminance per unit: K_m ∫ V dλ (trapezoids, exact on V's table).
  SpectrumTable v = test::catalog().loadSpectrum("V");
  double integralV = 0.0;
  for (std::size_t i = 1; i < v.wavelengths().size(); ++i)
    integralV += 0.5 * (v.values()[i] + v.values()[i - 1]) * (v.wavelengths()[i] - v.wavelengths()[i - 1]);
  const double perUnit = 683.002 * integralV;

  // Receivers on the axis and 30° off it at 1, 5 and 50 diameters, facing the light.
  const double diameters[] = {1, 5, 50};
  std::vector<Comparison> comparisons;
  std::vector<double> farField, exact;
  for (bool asLuminaire : {true, false}) {
    SceneDescription d = test::emptyScene(8, Vec3(0, 0, 5), Vec3(0, 0, 0), 30.0f);
    if (asLuminaire) {
      d.pointLights.push_back(luminaire(Vec3(0), table, EmissionUnit::kMultiplier, 1.0));
    } else {
      ShapeDesc disk;
      disk.geometry = DiskShape{float(r)};
      disk.toWorld = glm::rotate(Mat4(1.0f), 1.5707963f, Vec3(1, 0, 0));  // +z to −y
      disk.emission = test::emission(SpectrumTable::constant(1.0, 300, 900, "flat"), EmissionUnit::kRadiometric,
                                     L / perUnit);
      d.shapes.push_back(disk);
    }
    for (double k : diameters)
      for (double off : {0.0, 30.0}) {
        double dist = k * 2 * r, a = off * kDeg;
        DVec3 p(dist * std::sin(a), -dist * std::cos(a), 0.0);
        d.sensors.points.push_back({std::to_string(int(k)) + " diameters, " + std::to_string(int(off)) + "°", {},
                                    Vec3(p), Vec3(glm::normalize(-p))});
      }
    Scene scene(d, test::catalog());
    std::vector<double> ref;
    if (asLuminaire) {
      ref = inverseSquare(d, DVec3(0), {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
                          [&](double, double g) { return g <= 90 ? i0 * std::cos(g * kDeg) : 0.0; });
      farField = ref;
    } else {
      Polygon polygon;
      for (int i = 0; i < kDiskSegments; ++i) {
        double phi = 2 * kPiD * i / kDiskSegments;  // object xy, then +z to −y: (x, y, 0) -> (x, 0, y)
        polygon.push_back({r * std::cos(phi), 0.0, r * std::sin(phi)});
      }
      for (const IrradiancePointDesc& s : d.sensors.points)
        ref.push_back(oneSidedPolygonIrradiance(polygon, DVec3(0, -1, 0), DVec3(s.position),
                                                glm::normalize(DVec3(s.normal)), L));
      exact = ref;
    }
    std::vector<test::MeanEstimate> m = measureOverSeeds(scene, d, directOnly(asLuminaire ? 128 : 2048, 400), 16);
    for (std::size_t i = 0; i < m.size(); ++i)
      comparisons.push_back({std::string(asLuminaire ? "cosine file, " : "disk, ") + d.sensors.points[i].name,
                             m[i], ref[i], asLuminaire ? 1e-4 : 0.0});
  }
  expectAgreement(comparisons, true);
  // The five-times rule: from 5 diameters on the point's far field is
  // within 1 % of the disk; at 1 diameter it is not.
  for (std::size_t i = 0; i < exact.size(); ++i) {
    double relative = std::abs(farField[i] / exact[i] - 1);
    std::printf("far field / disk at %s: %.5f\n", comparisons[i].what.c_str(), farField[i] / exact[i]);
    if (i >= 2) EXPECT_LT(relative, 0.0101) << i;
    else EXPECT_GT(relative, 0.03) << i;
  }
}


// The near-field model (a luminous opening, core/render/lights.h
// AreaLight::table): an emission with `photometry` on a rectangle or disk
// has radiance I(ω) / (A cos θ).
ShapeDesc opening(std::variant<RectangleShape, DiskShape> geometry, std::shared_ptr<const PhotometricTable> table) {
  ShapeDesc s;
  std::visit([&](auto g) { s.geometry = g; }, geometry);
  s.toWorld = glm::rotate(Mat4(1.0f), 1.5707963f, Vec3(1, 0, 0));  // +z to −y: facing down, at the origin
  s.emission = test::emission(SpectrumTable::constant(1.0, 300, 900, "flat"), EmissionUnit::kMultiplier, 1.0);
  s.emission->photometry = PhotometryDesc{"test.ies", std::move(table)};
  return s;
}

TEST(LuminaireIrradiance, NearFieldCosineFileOnADiskIsTheLambertianDisk) {
  // I = I0 cos γ over an opening of area A is the radiance I0 / A
  // everywhere: exactly a Lambertian disk, seen from anywhere.
  const double r = 0.1, i0 = 500.0;
  const double area = 0.5 * kDiskSegments * r * r * std::sin(2 * kPiD / kDiskSegments);
  auto table = typeCTable(1.0, [&](double, double g) { return g <= 90 ? i0 * std::cos(g * kDeg) : 0.0; });
  SceneDescription d = test::emptyScene(8, Vec3(0, 0, 5), Vec3(0, 0, 0), 30.0f);
  d.shapes.push_back(opening(DiskShape{float(r)}, table));
  const Vec3 at[] = {{0, -0.02f, 0}, {0, -0.2f, 0}, {0.15f, -0.05f, 0.02f}, {0.3f, -0.01f, 0}, {0, -2, 0}};
  const Vec3 facing[] = {{0, 1, 0}, {0.3f, 1, 0}, {0, 1, 0}, {-1, 0.2f, 0}, {0, 1, 0}};
  for (int i = 0; i < 5; ++i)
    d.sensors.points.push_back({"receiver " + std::to_string(i), {}, at[i], glm::normalize(facing[i])});
  Polygon polygon;
  for (int i = 0; i < kDiskSegments; ++i) {
    double phi = 2 * kPiD * i / kDiskSegments;
    polygon.push_back({r * std::cos(phi), 0.0, r * std::sin(phi)});
  }
  Scene scene(d, test::catalog());
  std::vector<test::MeanEstimate> m = measureOverSeeds(scene, d, directOnly(4096, 500), 16);
  std::vector<Comparison> comparisons;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const IrradiancePointDesc& s = d.sensors.points[i];
    double e = oneSidedPolygonIrradiance(polygon, DVec3(0, -1, 0), DVec3(s.position),
                                         glm::normalize(DVec3(s.normal)), i0 / area);
    // The 1° table's bilinear cos γ is within 3.8e-5 of the cosine.
    comparisons.push_back({"cosine opening, " + s.name, m[i], e, 1e-4});
  }
  expectAgreement(comparisons, true);
}

TEST(LuminaireIrradiance, NearFieldIsotropicRectangleGivesIntensityTimesSolidAngleOverArea) {
  // Radiance I0 / (A cos θ): a receiver on the axis, parallel to the
  // opening, gets E = (I0 / A) ∫ cos θ_r / d² dA = I0 Ω / A, Ω the solid
  // angle of the rectangle, 4 atan(ab / (h √(a² + b² + h²))) for half-sides
  // a, b at height h. Far away that is I0 / h², the point's law.
  const double a = 0.3, b = 0.15, i0 = 1000.0;
  SceneDescription d = test::emptyScene(8, Vec3(0, 0, 5), Vec3(0, 0, 0), 30.0f);
  d.shapes.push_back(opening(RectangleShape{float(2 * a), float(2 * b)}, isotropicIes(i0)));
  const double heights[] = {0.01, 0.1, 0.5, 3.0, 30.0};
  std::vector<double> ref;
  for (double h : heights) {
    d.sensors.points.push_back({"h = " + std::to_string(h), {}, Vec3(0, float(-h), 0), Vec3(0, 1, 0)});
    ref.push_back(i0 * 4 * std::atan(a * b / (h * std::sqrt(a * a + b * b + h * h))) / (4 * a * b));
  }
  EXPECT_NEAR(ref.back(), i0 / (30.0 * 30.0), 1e-4 * ref.back());
  Scene scene(d, test::catalog());
  std::vector<test::MeanEstimate> m = measureOverSeeds(scene, d, directOnly(4096, 600), 16);
  std::vector<Comparison> comparisons;
  for (std::size_t i = 0; i < m.size(); ++i)
    comparisons.push_back({"isotropic opening, " + d.sensors.points[i].name, m[i], ref[i]});
  expectAgreement(comparisons, true);
}

}  // namespace
}  // namespace phosphor::validation
