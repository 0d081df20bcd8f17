// Estimator consistency (issue 14): every shipped scene, rendered small,
// with every combination of technique (MIS, BSDF sampling alone, light
// sampling alone), wavelength sampler (hero, visible, cmis) and integrator
// (path, reuse), must converge to the same image. Each technique misses
// what the others see when a shadow ray, an emission lookup or an MIS weight
// is wrong, so a visibility or weighting fault shows up as a difference.
// This is verification, not validation: all of these share the scene, the
// materials and the lights; tests/validation/ also compares with answers
// Phosphor did not compute.
//
// The statistic. Two independent renders A (the reference: path, cmis,
// MIS) and B (a variant) give per 3×3 block b (the reuse block, whose
// pixels share wavelengths and samples; blocks are independent) the
// difference d_b of their block means, with E[d_b] = 0 whatever the
// image if both estimators are unbiased. Over a tile of n blocks,
// mean(d)/SE(d) is a t statistic with n − 1 degrees of freedom. Tiles: the
// four quadrants (64 blocks each) and the whole image (256 blocks), for
// every sensor channel. About 20 scenes × 17 variants × 5 tiles × 3
// channels = 5 100 comparisons; |t| < 5 each, a false-alarm rate per
// comparison of 5·10⁻⁶ for t with 63 degrees of freedom (Bonferroni:
// 0.03 over the suite). Seeds are fixed, and renders are bit-identical
// for any thread count, so the outcome is deterministic.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/render/scene.h"
#include "core/scene/scene_parser.h"
#include "integrators/irradiance/irradiance_measurement.h"
#include "integrators/path/path_integrator.h"
#include "integrators/reuse/reuse_integrator.h"
#include "integrators/wavelength_samplers.h"
#include "support/builtin_catalog.h"
#include "support/z_test.h"
#include "validation/seed_statistics.h"

namespace phosphor {
namespace {

constexpr int kSize = 48, kBlock = 3, kSpp = 32;
constexpr double kMaxT = 5.0;

struct Variant {
  const char* integrator;
  const char* wavelengths;
  Technique technique;
  const char* techniqueName;
};

std::vector<Variant> variants() {
  std::vector<Variant> v;
  const std::pair<Technique, const char*> techniques[] = {
      {Technique::kMis, "mis"}, {Technique::kBsdf, "bsdf"}, {Technique::kNee, "nee"}};
  for (const char* integrator : {"path", "reuse"})
    for (const char* wavelengths : {"hero", "visible", "cmis"})
      for (auto [t, name] : techniques)
        if (!(std::string(integrator) == "path" && std::string(wavelengths) == "cmis" && t == Technique::kMis))
          v.push_back({integrator, wavelengths, t, name});
  return v;
}

// Where an estimator is consistent but cannot converge at a test's budget:
// its rare events (a lamp BSDF sampling must hit, a line the wavelength
// sampler must land on) happen a handful of times or never in the 74 000
// paths of a render, so its sample variance does not represent its
// variance and no t statistic means anything. These are the cases hero
// wavelength sampling and BSDF sampling are known to fail at, and the
// reason cmis and MIS exist; every other combination is compared.
struct Exclusion {
  const char* scene;
  bool bsdf;            // BSDF sampling alone: small lamps
  bool hero;            // hero and visible wavelengths: line spectra
};
constexpr Exclusion kExclusions[] = {
    {"hard-tiny-light", true, false},            // a 0.1 mm sphere lamp
    {"hard-high-ior", true, false},              // a 5 cm disk lamp, seen in near-mirror spheres
    {"hard-bright-line-dim-lamp", true, true},   // a 5 cm sphere lamp with a 532 nm laser line
    // The glow comes from a 6 cm UV sphere lamp, which BSDF sampling must hit:
    // its lower-right quadrant's Z gives t = -5.6 to -6.2 on three of six
    // seeds at 32 spp, unsplit as split, and +0.8 on a seed that hit it.
    {"brightener-uv", true, false},
    {"hard-narrow-line", false, true},           // a line narrower than 1 nm
    {"laser-plane", false, true},                // a 532 nm laser line
    {"line-lamps", false, true},                 // low-pressure sodium and mercury lines
};

bool excluded(const std::string& scene, const Variant& v) {
  for (const Exclusion& e : kExclusions) {
    if (scene != e.scene) continue;
    if (e.bsdf && v.technique == Technique::kBsdf) return true;
    if (e.hero && std::string(v.wavelengths) != "cmis") return true;
  }
  return false;
}

SceneDescription shippedScene(const std::string& name) {
  return parseSceneFile(std::filesystem::path(PHOSPHOR_SOURCE_DATA_DIR) / "scenes" / (name + ".json"),
                        test::builtinCatalog());
}

std::vector<std::string> shippedScenes() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(PHOSPHOR_SOURCE_DATA_DIR) / "scenes"))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> scenesWithSensors() {
  std::vector<std::string> names;
  for (const std::string& name : shippedScenes())
    if (!shippedScene(name).sensors.empty())
      names.push_back(name);
  return names;
}

Film renderVariant(const SceneDescription& desc, const Variant& v, std::uint32_t seed) {
  Scene scene(desc, test::builtinCatalog());
  WavelengthDistribution wavelengths = makeWavelengthSampler(*fromName<WavelengthSampling>(v.wavelengths), scene.sensor(), scene.lights());
  PathRenderOptions o;
  o.path.maxDepth = desc.render.maxDepth;
  o.path.dispersion = desc.render.dispersion;
  o.path.technique = v.technique;
  o.budget.samplesPerPixel = kSpp;
  o.seed = seed;
  o.exposure = desc.camera.exposure;
  if (std::string(v.integrator) == "reuse") return renderWithReuse(scene, wavelengths, o, ReuseSettings{kBlock}).film;
  return renderPathTraced(scene, wavelengths, o).film;
}

double blockMean(const Film& f, int bx, int by, std::size_t c) {
  double sum = 0.0;
  for (int y = by * kBlock; y < (by + 1) * kBlock; ++y)
    for (int x = bx * kBlock; x < (bx + 1) * kBlock; ++x) sum += f.mean(x, y, c);
  return sum / (kBlock * kBlock);
}

class EstimatorConsistency : public ::testing::TestWithParam<std::string> {};
class SensorConsistency : public ::testing::TestWithParam<std::string> {};

TEST_P(EstimatorConsistency, EveryTechniqueSamplerAndIntegratorAgrees) {
  const std::string name = GetParam();
  SceneDescription desc = shippedScene(name);
  desc.camera.width = desc.camera.height = kSize;
  desc.camera.crop = {0, 0, 0, 0};
  // The beauty only, which path reuse renders for one light group (the
  // group layers are light_groups_test's).
  for (ShapeDesc& s : desc.shapes)
    if (s.emission) s.emission->group = kDefaultLightGroup;
  for (PointLightDesc& l : desc.pointLights) l.emission.group = kDefaultLightGroup;
  for (SpotLightDesc& l : desc.spotLights) l.emission.group = kDefaultLightGroup;
  const Film reference = renderVariant(desc, {"path", "cmis", Technique::kMis, "mis"}, 1);
  const int blocks = kSize / kBlock;
  int compared = 0;
  for (const Variant& v : variants()) {
    if (excluded(name, v)) continue;
    const Film film = renderVariant(desc, v, 2);
    for (int tile = 0; tile < 5; ++tile) {
      // Quadrants 0-3, then the whole image.
      int x0 = tile < 4 ? (tile % 2) * blocks / 2 : 0, y0 = tile < 4 ? (tile / 2) * blocks / 2 : 0;
      int n = tile < 4 ? blocks / 2 : blocks;
      for (std::size_t c = 0; c < reference.channelCount(); ++c) {
        test::MeanEstimate d;
        for (int by = y0; by < y0 + n; ++by)
          for (int bx = x0; bx < x0 + n; ++bx) d.add(blockMean(film, bx, by, c) - blockMean(reference, bx, by, c));
        ++compared;
        EXPECT_LT(std::abs(test::zScore(d, 0.0)), kMaxT)
            << name << ": " << v.integrator << "/" << v.wavelengths << "/" << v.techniqueName << " against "
            << "path/cmis/mis, " << (tile < 4 ? fmt::format("quadrant {}", tile) : "whole image") << ", channel "
            << reference.channels()[c] << ": difference " << test::describe(d, 0.0);
      }
    }
  }
  EXPECT_GT(compared, 0);
}

// The scene's irradiance sensors, where it has them: every technique and
// wavelength sampler against cmis with MIS, reading by reading
// (illuminance). A reading's own standard error overstates the error up to
// 600× (issue 17), which would let a 1.5 lx reading pass for 575 lx, so
// the error comes from kSeeds independent runs (validation/seed_statistics.h):
// t = (m_v − m_ref) / √(se_v² + se_ref²), its threshold Student's t with
// kSeeds − 1 degrees of freedom (fewer than the Welch count: conservative)
// at the family-wise kFamilyAlpha over every comparison of the scene.
TEST_P(SensorConsistency, SensorsAgreeForEveryTechniqueAndSampler) {
  // BSDF sampling alone finds a lamp 2-3 m away once in a few hundred
  // samples, so it gets 16× the samples.
  constexpr int kSeeds = 16, kSensorSpp = 1024, kBsdfSensorSpp = 16384;
  constexpr std::size_t kMaxReadings = 12;
  const std::string name = GetParam();
  SceneDescription desc = shippedScene(name);
  Scene scene(desc, test::builtinCatalog());
  // Grids become points, and at most kMaxReadings of all points, evenly
  // spaced, are measured.
  std::vector<IrradiancePointDesc> points = desc.sensors.points;
  for (const IrradianceGridDesc& g : desc.sensors.grids) {
    std::vector<Vec3> at = g.points();
    for (std::size_t i = 0; i < at.size(); ++i)
      points.push_back({fmt::format("{}[{}]", g.name, i), g.where, at[i], g.normal});
  }
  desc.sensors.grids.clear();
  desc.sensors.points.clear();
  for (std::size_t i = 0, stride = (points.size() + kMaxReadings - 1) / kMaxReadings; i < points.size(); i += stride)
    desc.sensors.points.push_back(points[i]);
  auto measure = [&](const char* wavelengths, Technique t, std::uint32_t seed) {
    IrradianceOptions o;
    o.path.maxDepth = desc.render.maxDepth;
    o.path.dispersion = desc.render.dispersion;
    o.path.technique = t;
    o.wavelengths = *fromName<WavelengthSampling>(wavelengths);
    o.sppOverride = t == Technique::kBsdf ? kBsdfSensorSpp : kSensorSpp;
    o.seed = seed;
    return validation::measureOverSeeds(scene, desc, o, kSeeds);
  };
  const std::vector<test::MeanEstimate> reference = measure("cmis", Technique::kMis, 1000);
  std::vector<std::pair<std::string, std::vector<test::MeanEstimate>>> measured;
  for (const Variant& v : variants())
    if (std::string(v.integrator) == "path" && !excluded(name, v))
      measured.emplace_back(fmt::format("{}/{}", v.wavelengths, v.techniqueName),
                            measure(v.wavelengths, v.technique, 2000));
  const double limit =
      validation::studentTCritical(kSeeds - 1, validation::kFamilyAlpha / double(measured.size() * reference.size()));
  for (const auto& [variant, estimates] : measured)
    for (std::size_t i = 0; i < estimates.size(); ++i)
      EXPECT_LT(std::abs(test::zScore(estimates[i], reference[i])), limit)
          << name << ": sensor '" << desc.sensors.points[i].name << "', illuminance, " << variant << " "
          << estimates[i].mean() << " ± " << estimates[i].standardError() << " lx against cmis/mis "
          << reference[i].mean() << " ± " << reference[i].standardError() << " (limit " << limit << " SE)";
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  std::replace(s.begin(), s.end(), '-', '_');
  return s;
}

INSTANTIATE_TEST_SUITE_P(ShippedScenes, EstimatorConsistency, ::testing::ValuesIn(shippedScenes()), testName);
INSTANTIATE_TEST_SUITE_P(ShippedScenes, SensorConsistency, ::testing::ValuesIn(scenesWithSensors()), testName);

}  // namespace
}  // namespace phosphor
