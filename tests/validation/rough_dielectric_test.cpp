// Direct lighting through a rough dielectric interface against a numerical
// integral of the microfacet BTDF (validation/rough_dielectric_reference.h).
//
// The scene: a 40 × 40 m rough glass sheet (GGX α, constant η = 1.5) at
// y = 0, a 40 × 40 m Lambertian lamp of luminance L 5 cm above it facing
// down, and receivers 5 cm below the sheet facing up; nothing else. Light
// crosses the interface once, so the paths are receiver → sheet → lamp:
// max_depth 2 (max_depth 1 would end at the sheet's vertex, and a deeper
// path has nowhere to go: the lamp absorbs, and what the sheet reflects
// down leaves the scene). The sheet's normal picks the side of the glass
// (docs: η is inside relative to outside, the inside is behind the normal):
// facing the lamp, light goes from air into glass (the receiver is in the
// glass half-space, η_rel = 1.5); facing the receiver, from glass into air
// (η_rel = 1/1.5, with total internal reflection).
//
// The reference assumes an infinite sheet and lamp. From a receiver, the
// sheet beyond 20 m lies beyond atan(20 / 0.05) = 89.86° and carries
// cos² of that, 6·10⁻⁶, of its cosine-weighted irradiance; from the sheet
// near the receiver the lamp is missing only beyond the same angle. The
// reference's tolerance is 10⁻⁴ relative (the finite sheet plus the
// quadrature's error, checked below).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "render/render_test_scenes.h"
#include "validation/rough_dielectric_reference.h"
#include "validation/seed_statistics.h"

namespace phosphor::validation {
namespace {

constexpr double kPiD = 3.14159265358979323846;

// ---- The reference itself ------------------------------------------------

TEST(RoughDielectricReference, FresnelAtNormalIncidenceAndTotalInternalReflection) {
  EXPECT_NEAR(fresnelDielectric(1.0, 1.5), 0.04, 1e-12);  // ((η − 1)/(η + 1))²
  EXPECT_NEAR(fresnelDielectric(1.0, 1 / 1.5), 0.04, 1e-12);
  EXPECT_EQ(fresnelDielectric(0.5, 1 / 1.5), 1.0);  // sin θ = 0.87 > 1/1.5
  EXPECT_NEAR(fresnelDielectric(1e-9, 1.5), 1.0, 1e-8);
}

TEST(RoughDielectricReference, SmoothLimitIsTheTransmittedFlux) {
  // Air to glass: 1 − R̄ with R̄ = 0.0918 the cosine-weighted hemispherical
  // reflectance of n = 1.5 (e.g. Duntley 1942; Judd 1942), and glass to
  // air the same flux over η² (the radiance theorem).
  const double airToGlass = smoothTransmittedIrradianceOverRadiance(1.5);
  EXPECT_NEAR(airToGlass / kPiD, 1 - 0.0918, 5e-4);
  EXPECT_NEAR(smoothTransmittedIrradianceOverRadiance(1 / 1.5) * 1.5 * 1.5, airToGlass, 1e-6 * airToGlass);
  // A nearly smooth microfacet surface converges to it (G2 → 1, D → δ).
  RoughTransmission t;
  t.alpha = 0.002;
  t.nodes = 128;
  EXPECT_NEAR(transmittedIrradianceOverRadiance(t), airToGlass, 1e-4 * airToGlass);
}

TEST(RoughDielectricReference, ConvergesAndIsReciprocal) {
  for (double alpha : {0.3, 0.6}) {
    RoughTransmission t;
    t.alpha = alpha;
    t.nodes = 64;
    double coarse = transmittedIrradianceOverRadiance(t);
    t.nodes = 128;
    double fine = transmittedIrradianceOverRadiance(t);
    EXPECT_NEAR(coarse, fine, 2e-5 * fine) << alpha;
    // Reciprocity of the BTDF (f/η_o² symmetric): E_{glass→air} η² = E_{air→glass}.
    t.eta = 1 / 1.5;
    double back = transmittedIrradianceOverRadiance(t);
    EXPECT_NEAR(back * 1.5 * 1.5, fine, 2e-5 * fine) << alpha;
    // Rough facets lose energy to masking and shadowing. Through the
    // interface the height-correlated G2 = B(1 + Λi, 1 + Λo) lies below the
    // separable 1/((1 + Λi)(1 + Λo)) (a point visible from above is likely
    // high, from below likely low): the two models differ by 0.2 % at
    // α = 0.3 and 2 % at α = 0.6, which the comparison below resolves.
    t.eta = 1.5;
    t.g2 = MaskingShadowing::kSeparable;
    double separable = transmittedIrradianceOverRadiance(t);
    EXPECT_LT(fine, separable);
    EXPECT_LT(separable, smoothTransmittedIrradianceOverRadiance(1.5));
    std::printf("  alpha %.1f: E/L %.6f (height-correlated), %.6f (separable), smooth %.6f\n", alpha, fine,
                separable, smoothTransmittedIrradianceOverRadiance(1.5));
  }
}

// ---- Phosphor against it ---------------------------------------------------

struct SheetCase {
  double alpha;
  bool lampInAir;  // the sheet's normal faces the lamp
};

SceneDescription sheetScene(const SheetCase& c, double luminance) {
  SceneDescription d = test::emptyScene(8, Vec3(0, -1, 0), Vec3(0, 0, 0), 30.0f);
  MaterialDesc glass;
  glass.name = "rough glass";
  DielectricDesc dielectric;
  dielectric.ior = 1.5;
  dielectric.roughness = float(c.alpha);
  glass.model = dielectric;
  d.materials.push_back(glass);
  const float g = 0.05f;
  ShapeDesc sheet;
  sheet.geometry = RectangleShape{40, 40};
  // +z to +y (facing the lamp) or to −y (facing the receivers).
  sheet.toWorld = glm::rotate(Mat4(1.0f), c.lampInAir ? -1.5707963f : 1.5707963f, Vec3(1, 0, 0));
  sheet.material = 0;
  d.shapes.push_back(sheet);
  ShapeDesc lamp;
  lamp.geometry = RectangleShape{40, 40};
  lamp.toWorld = glm::translate(Mat4(1.0f), Vec3(0, g, 0)) * glm::rotate(Mat4(1.0f), 1.5707963f, Vec3(1, 0, 0));
  lamp.emission = test::emission(SpectrumTable::constant(1.0, 300, 900, "flat"), EmissionUnit::kLuminance, luminance);
  d.shapes.push_back(lamp);
  // Eight receivers within 1.6 m of the centre: the same expectation (the
  // sheet is 20 m from them), independent sample streams.
  for (int i = 0; i < 8; ++i)
    d.sensors.points.push_back(
        {"under the sheet", {}, Vec3(0.2f * i * std::cos(2.4f * i), -g, 0.2f * i * std::sin(2.4f * i)), Vec3(0, 1, 0)});
  return d;
}

TEST(RoughDielectricTransmission, MatchesTheIntegralOfTheBtdf) {
  const double luminance = 1000.0;
  std::vector<Comparison> comparisons;
  for (SheetCase c : {SheetCase{0.3, true}, SheetCase{0.6, true}, SheetCase{0.3, false}, SheetCase{0.6, false}}) {
    RoughTransmission t;
    t.alpha = c.alpha;
    t.eta = c.lampInAir ? 1.5 : 1 / 1.5;
    t.nodes = 96;
    const double reference = luminance * transmittedIrradianceOverRadiance(t);
    SceneDescription d = sheetScene(c, luminance);
    Scene scene(d, test::catalog());
    IrradianceOptions o;
    o.path.maxDepth = 2;
    o.sppOverride = 4096;
    o.seed = 5000;
    // Per run, the mean over the eight receivers: from inside the glass
    // about half the receiver's cosine-weighted directions lie beyond the
    // critical angle and see nothing, so one receiver's estimate is noisy.
    std::vector<std::vector<double>> runs = runMeans(scene, d, o, 16);
    test::MeanEstimate pooled;
    for (std::size_t r = 0; r < runs[0].size(); ++r) {
      double sum = 0.0;
      for (const std::vector<double>& reading : runs) sum += reading[r];
      pooled.add(sum / double(runs.size()));
    }
    comparisons.push_back({std::string(c.lampInAir ? "air to glass" : "glass to air") + ", alpha " +
                               std::to_string(c.alpha) + ", mean of 8 receivers",
                           pooled, reference, 1e-4});
  }
  expectAgreement(comparisons, true);
}

}  // namespace
}  // namespace phosphor::validation
