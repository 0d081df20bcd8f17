// Shadow rays (Scene::visible, DESIGN.md §5a): a ray from a receiver to a
// point sampled on a lamp is never stopped by the lamp itself, and is always
// stopped by an occluder in front of it, at scene scales from 1 mm to 1 km,
// at grazing angles, and far from the lamp. Round 1 failed the first half:
// a fixed epsilon shorter than the hit distance's float error let the ray
// hit its own lamp (issue 14). Deterministic: every case must hold for
// every sample, so no tolerance is involved.

#include <cmath>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/render/sampler.h"
#include "core/render/scene.h"
#include "core/scene/scene_parser.h"
#include "support/builtin_catalog.h"

namespace phosphor {
namespace {

// A square lamp of side `size` at height `height` facing down (−y), a floor
// of half-width `floor` at y = 0, and optionally an occluder: a square of
// side 2·size parallel to the lamp, `gap` below it. Everything scaled by s.
std::string lampScene(double s, double size, double height, double floor, double gap, bool flushCeiling) {
  std::string shapes = fmt::format(
      R"({{"type": "rectangle", "width": {0}, "height": {0}, "material": "grey",
           "emission": {{"spectrum": [[360, 1], [830, 1]], "scale": 1}},
           "transform": {{"rotate": {{"axis": [1, 0, 0], "angle": 90}}, "translate": [0, {1}, 0]}}}},
         {{"type": "rectangle", "width": {2}, "height": {2}, "material": "grey",
           "transform": {{"rotate": {{"axis": [1, 0, 0], "angle": -90}}}}}})",
      size * s, height * s, 2 * floor * s);
  if (gap > 0)
    shapes += fmt::format(
        R"(, {{"type": "rectangle", "width": {0}, "height": {0}, "material": "grey",
               "transform": {{"rotate": {{"axis": [1, 0, 0], "angle": 90}}, "translate": [0, {1}, 0]}}}})",
        2 * size * s, (height - gap) * s);
  if (flushCeiling)
    shapes += fmt::format(
        R"(, {{"type": "rectangle", "width": {0}, "height": {0}, "material": "grey",
               "transform": {{"rotate": {{"axis": [1, 0, 0], "angle": 90}}, "translate": [0, {1}, 0]}}}})",
        2 * floor * s, height * s);
  return fmt::format(R"({{"camera": {{"position": [0, {0}, {1}], "look_at": [0, 0, 0], "resolution": [4, 4]}},
                         "materials": {{"grey": {{"type": "diffuse", "reflectance": 0.5}}}},
                         "shapes": [{2}]}})",
                     0.5 * height * s, 3 * floor * s, shapes);
}

struct Counts {
  int tried = 0, visible = 0;
};

// From receivers on the floor at distances `reach` (in lamp heights) from
// the point below the lamp, toward points the light set samples on the lamp.
Counts traceToLamp(const Scene& scene, double s, double height, const std::vector<double>& reach, int samples) {
  LanePowers powers = scene.lights().makeScratch();
  WavelengthSample lambda;
  lambda.lambda.fill(550.0);
  lambda.pdf.fill(1.0 / 470.0);
  scene.lights().evaluate(lambda, powers);
  Counts c;
  for (double r : reach) {
    for (int azimuth = 0; azimuth < 8; ++azimuth) {
      double phi = 2.0 * 3.14159265358979 * (azimuth + 0.37) / 8.0;
      Vec3 origin(float(r * height * s * std::cos(phi)), 0.0f, float(r * height * s * std::sin(phi)));
      // The receiver as a camera ray finds it: a hit on the floor.
      std::optional<SurfaceHit> hit = scene.intersect(origin + Vec3(0.0f, float(1e-5 * height * s), 0.0f),
                                                      Vec3(0.0f, -1.0f, 0.0f));
      if (!hit) ADD_FAILURE() << "no floor under " << origin.x << ", " << origin.z;
      if (!hit) continue;
      PixelSampler sampler(1234u);
      for (int i = 0; i < samples; ++i) {
        sampler.start(azimuth, int(r), std::uint32_t(i));
        Vec2 u = sampler.next2D();
        std::optional<LightSample> ls = scene.lights().sample(hit->position, 0.5, u, powers);
        if (!ls) continue;
        ++c.tried;
        c.visible += scene.visible(hit->point(), ls->target);
      }
    }
  }
  return c;
}

// A scene text parsed and built, with the built-in spectra.
Scene build(const std::string& text, const std::string& name) {
  return Scene(parseSceneText(text, name, ".", test::builtinCatalog()), test::builtinCatalog());
}

// Lamp heights away along the floor: near, 3 to 10 lamp sizes, and far out
// where the lamp is seen at 84 to 89.4 degrees off its normal.
const std::vector<double> kReach = {0.0, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0};

class ShadowRayScale : public ::testing::TestWithParam<double> {};

TEST_P(ShadowRayScale, NeverHitsItsOwnLamp) {
  double s = GetParam();
  Scene scene = build(lampScene(s, 0.25, 1.0, 120.0, 0.0, false), "lamp.json");
  Counts c = traceToLamp(scene, s, 1.0, kReach, 64);
  EXPECT_GT(c.tried, 3000);
  EXPECT_EQ(c.visible, c.tried) << "scale " << s << ": " << c.tried - c.visible << " of " << c.tried
                                << " shadow rays stopped with nothing between receiver and lamp";
}

TEST_P(ShadowRayScale, LampFlushOnACeilingStaysVisible) {
  double s = GetParam();
  Scene scene = build(lampScene(s, 0.25, 1.0, 120.0, 0.0, true), "flush.json");
  Counts c = traceToLamp(scene, s, 1.0, kReach, 64);
  EXPECT_EQ(c.visible, c.tried) << "scale " << s;
}

TEST_P(ShadowRayScale, AnOccluderJustInFrontOfTheLampBlocks) {
  // A sheet 10⁻³ lamp heights below the lamp, twice its size: every ray
  // that reaches the lamp from below passes through it (at the far
  // receivers too, where it is 10⁻³ away across a ray at 89 degrees).
  double s = GetParam();
  Scene scene = build(lampScene(s, 0.25, 1.0, 120.0, 1e-3, false), "occluded.json");
  Counts c = traceToLamp(scene, s, 1.0, {0.0, 0.3, 1.0, 3.0, 10.0, 30.0}, 64);
  EXPECT_GT(c.tried, 3000);
  EXPECT_EQ(c.visible, 0) << "scale " << s << ": " << c.visible << " rays passed the occluder";
}

INSTANTIATE_TEST_SUITE_P(MillimetreToKilometre, ShadowRayScale, ::testing::Values(1e-3, 1e-1, 1.0, 10.0, 1e3),
                         [](const auto& param) { return fmt::format("scale_{}", param.index); });

TEST(ShadowRay, OccluderNearTheReceiverBlocks) {
  // A sheet 10⁻⁴ m above a floor point, beneath the lamp: blocks all.
  Scene scene = build(lampScene(1.0, 0.25, 1.0, 5.0, 1.0 - 1e-4, false), "low.json");
  Counts c = traceToLamp(scene, 1.0, 1.0, {0.0, 0.2}, 64);
  EXPECT_EQ(c.visible, 0);
}

TEST(ShadowRay, ContinuationRaysDoNotHitTheSurfaceTheyLeave) {
  // BSDF rays leave a floor point at every scale and at grazing elevations:
  // the first hit must not be the floor itself.
  for (double s : {1e-3, 1.0, 1e3}) {
    Scene scene = build(lampScene(s, 0.25, 1.0, 120.0, 0.0, false), "floor.json");
    int selfHits = 0, rays = 0;
    for (double x : {0.0, 7.3, 111.0}) {
      std::optional<SurfaceHit> hit = scene.intersect(Vec3(float(x * s), float(0.5 * s), 0.1f * float(s)),
                                                      Vec3(0.0f, -1.0f, 0.0f));
      ASSERT_TRUE(hit);
      for (double elevation : {1e-4, 1e-2, 0.3, 1.5}) {
        for (int a = 0; a < 16; ++a) {
          double phi = a * 0.3927;
          Vec3 w(float(std::cos(elevation) * std::cos(phi)), float(std::sin(elevation)),
                 float(std::cos(elevation) * std::sin(phi)));
          std::optional<SurfaceHit> next = scene.intersect(offsetRayOrigin(hit->point(), w), w);
          ++rays;
          selfHits += next && next->primitive.mesh == hit->primitive.mesh;
        }
      }
    }
    EXPECT_EQ(selfHits, 0) << "scale " << s << ": " << selfHits << " of " << rays;
  }
}

}  // namespace
}  // namespace phosphor
