// Light groups (README "Light groups"): the group layers of a render add
// up to its beauty (the same terms, bucketed: to double rounding in the
// film), each group's layer has the expectation of a render of that
// group's lights alone (a z-test of independent renders per region, at
// kComparisonZ standard errors), a scene of one group has no extra
// channels, and per-group sensor values follow the inverse-square cosine
// law of each group's point light (kZTestSigmas standard errors, each
// reading's own), adding up to the combined value.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "integrators/irradiance/irradiance_measurement.h"
#include "integrators/light_group_channels.h"
#include "integrators/path/path_tracer.h"
#include "integrators/reuse/reuse_integrator.h"
#include "render/render_test_scenes.h"
#include "spectral/photometry/photometric_file.h"

namespace phosphor::test {
namespace {

// A grey floor and back wall lit by a point light (group "lamp") and an
// emitting rectangle that the camera sees (group "panel"): both next-event
// estimation and emission found by BSDF sampling and the camera.
SceneDescription twoGroupScene(bool lamp = true, bool panel = true) {
  SceneDescription d = emptyScene(24, Vec3(0, 1.2f, 3.0f), Vec3(0, 0.8f, 0), 60.0f);
  d.materials.push_back(diffuse("grey", SpectrumTable::constant(0.5, 300, 900, "grey")));
  ShapeDesc floor;
  floor.geometry = RectangleShape{4, 4};
  floor.material = 0;
  floor.toWorld = glm::rotate(Mat4(1.0f), -1.5707963f, Vec3(1, 0, 0));
  d.shapes.push_back(floor);
  ShapeDesc wall;
  wall.geometry = RectangleShape{4, 3};
  wall.material = 0;
  wall.toWorld = glm::translate(Mat4(1.0f), Vec3(0, 1.5f, -1.0f));
  d.shapes.push_back(wall);
  if (panel) {
    ShapeDesc p;
    p.geometry = RectangleShape{0.6f, 0.4f};
    p.toWorld = glm::translate(Mat4(1.0f), Vec3(-0.8f, 1.4f, -0.9f));
    p.emission = emission(catalog().loadSpectrum("D65"), EmissionUnit::kLuminance, 400.0);
    p.emission->group = "panel";
    d.shapes.push_back(p);
  }
  if (lamp) {
    PointLightDesc l;
    l.position = Vec3(0.7f, 1.0f, 0.2f);
    l.emission = emission(catalog().loadSpectrum("LED-B3"), EmissionUnit::kLuminousIntensity, 50.0);
    l.emission.group = "lamp";
    d.pointLights.push_back(l);
  }
  return d;
}

std::size_t channelIndex(const Film& f, const std::string& name) {
  auto it = std::find(f.channels().begin(), f.channels().end(), name);
  if (it == f.channels().end()) throw std::logic_error("no channel " + name);
  return std::size_t(it - f.channels().begin());
}

TEST(LightGroups, GroupLayersAddUpToTheBeauty) {
  Film f = render(twoGroupScene(), 8, 6);
  ASSERT_EQ(f.channels(), (std::vector<std::string>{"X", "Y", "Z", "group.panel.X", "group.panel.Y", "group.panel.Z",
                                                    "group.lamp.X", "group.lamp.Y", "group.lamp.Z"}));
  double largest = 0.0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x)
      for (std::size_t c = 0; c < 3; ++c) {
        double beauty = f.mean(x, y, c), sum = f.mean(x, y, 3 + c) + f.mean(x, y, 6 + c);
        largest = std::max(largest, beauty);
        EXPECT_NEAR(sum, beauty, 1e-12 * beauty + 1e-300) << x << "," << y << " channel " << c;
      }
  EXPECT_GT(largest, 0.0);
}

TEST(LightGroups, OneGroupAddsNoChannels) {
  Film unnamed = render(twoGroupScene(true, false), 1, 2);
  EXPECT_EQ(unnamed.channels(), (std::vector<std::string>{"X", "Y", "Z"}));
  Scene scene(twoGroupScene(true, false), catalog());
  EXPECT_EQ(scene.lightGroups(), (std::vector<std::string>{"lamp"}));
  EXPECT_EQ(scene.lights().groupCount(), 1u);
  EXPECT_TRUE(PathTracer(scene, PathSettings{}).makeScratch().groupRadiance.empty());
}

// Each group's layer against an independent render (another seed) of the
// scene with that group's lights only: the same expectation per region.
TEST(LightGroups, EachGroupLayerIsARenderOfItsLightsAlone) {
  const int spp = 32;
  Film both = render(twoGroupScene(), spp, 6, 1);
  for (const auto& [group, alone] : {std::pair{"lamp", twoGroupScene(true, false)},
                                     std::pair{"panel", twoGroupScene(false, true)}}) {
    Film single = render(alone, spp, 6, 2);
    Film layer(both.width(), both.height(), {"X", "Y", "Z"});
    for (int y = 0; y < both.height(); ++y)
      for (int x = 0; x < both.width(); ++x) {
        double v[3];
        const char* xyz[3] = {"X", "Y", "Z"};
        for (int c = 0; c < 3; ++c) v[c] = both.mean(x, y, channelIndex(both, groupChannelName(group, xyz[c])));
        layer.add(x, y, v);
      }
    expectSameExpectation(layer, single, std::string("group ") + group);
  }
}

TEST(LightGroups, PathReuseRefusesSeveralGroups) {
  Scene scene(twoGroupScene(), catalog());
  WavelengthDistribution hero{UniformWavelengths(scene.sensor().minLambda(), scene.sensor().maxLambda())};
  PathRenderOptions o;
  o.budget.samplesPerPixel = 1;
  try {
    renderWithReuse(scene, hero, o, ReuseSettings{});
    FAIL() << "reuse rendered two light groups";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("render.integrator 'reuse' does not split light groups"), std::string::npos)
        << e.what();
  }
}

// An isotropic IES file of `candela`, through the real reader.
std::shared_ptr<const PhotometricTable> isotropicFile(double candela) {
  std::string text = "IESNA:LM-63-2002\n[TEST] isotropic\nTILT=NONE\n1 -1 1 3 1 1 2 0 0 0\n1 1 0\n0 90 180\n0\n";
  for (int k = 0; k < 3; ++k) text += std::to_string(candela) + " ";
  return std::make_shared<const PhotometricTable>(parseIesFile(text + "\n", "isotropic.ies").table);
}

// Two lights of known luminous intensity over a black floor, one per
// group: a point light and a measured luminaire (an isotropic file, which
// the render core builds as another kind of light): each group's
// illuminance at a sensor is I_g cos θ_g / d_g².
TEST(LightGroups, SensorValuesPerGroupFollowEachLightsClosedForm) {
  SceneDescription d = emptyScene(8, Vec3(0, 5, 5), Vec3(0, 0, 0), 30.0f);
  d.materials.push_back(diffuse("black", SpectrumTable::constant(0.0, 300, 900, "black")));
  ShapeDesc floor;
  floor.geometry = RectangleShape{20, 20};
  floor.material = 0;
  floor.toWorld = glm::rotate(Mat4(1.0f), -1.5707963f, Vec3(1, 0, 0));
  d.shapes.push_back(floor);
  const Vec3 where[2] = {Vec3(-1.0f, 2.0f, 0.0f), Vec3(1.5f, 3.0f, 0.5f)};
  const double intensity[2] = {300.0, 800.0};
  const char* names[2] = {"left", "right"};
  for (int k = 0; k < 2; ++k) {
    PointLightDesc l;
    l.position = where[k];
    if (k == 0) {
      l.emission = emission(catalog().loadSpectrum("LED-B3"), EmissionUnit::kLuminousIntensity, intensity[k]);
    } else {
      l.emission = emission(catalog().loadSpectrum("D65"), EmissionUnit::kMultiplier, 1.0);
      l.emission.photometry = PhotometryDesc{"isotropic.ies", isotropicFile(intensity[k])};
    }
    l.emission.group = names[k];
    d.pointLights.push_back(l);
  }
  IrradianceGridDesc grid;
  grid.name = "floor";
  grid.center = Vec3(0.2f, 0.001f, 0.1f);
  grid.normal = Vec3(0, 1, 0);
  grid.width = grid.height = 2.0f;
  grid.spacing = 1.0f;
  grid.columns = grid.rows = 2;
  d.sensors.grids.push_back(grid);
  Scene scene(d, catalog());
  IrradianceOptions o;
  o.sppOverride = 1024;
  IrradianceResults res = measureIrradiance(scene, d, catalog(), o);
  ASSERT_EQ(res.groups, (std::vector<std::string>{"left", "right"}));
  ASSERT_EQ(res.channels.size(), 3 * res.combinedChannels());
  EXPECT_EQ(res.channels[res.channelOf(std::size_t(res.photopicChannel), 1)], "group.right.illuminance");
  for (const IrradianceReading& r : res.readings) {
    double sum = 0.0;
    for (int g = 0; g < 2; ++g) {
      Vec3 toLight = where[g] - r.position;
      double dist = glm::length(toLight), expected = intensity[g] * (toLight.y / dist) / (dist * dist);
      double e = res.illuminance(r, g), se = r.standardError[res.channelOf(std::size_t(res.photopicChannel), g)];
      EXPECT_GT(se, 0.0);
      EXPECT_LT(std::abs(e - expected), kZTestSigmas * se + 1e-9 * expected)
          << names[g] << " at " << r.row << "," << r.column << ": " << e << " ± " << se << " vs " << expected;
      sum += e;
    }
    EXPECT_NEAR(sum, res.illuminance(r), 1e-12 * res.illuminance(r));
    for (std::size_t c = 0; c < res.combinedChannels(); ++c)
      for (int b = 0; b < res.batches; ++b) {
        auto at = [&](std::size_t channel) { return r.batchMeans[channel * std::size_t(res.batches) + std::size_t(b)]; };
        EXPECT_NEAR(at(res.channelOf(c, 0)) + at(res.channelOf(c, 1)), at(c), 1e-12 * std::abs(at(c)) + 1e-300);
      }
    EXPECT_NEAR(res.edi(r, 4, 0) + res.edi(r, 4, 1), res.edi(r, 4), 1e-12 * res.edi(r, 4));
  }
}

}  // namespace
}  // namespace phosphor::test
