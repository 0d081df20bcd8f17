// Lighting-study sensors in the scene file: points and grids read with
// their geometry, grid cells laid out as calculation grids are, bad blocks
// rejected at their line; and the α-opic daylight efficacies of D65 that
// the shipped tables give, against CIE S 026:2018 (Table 4: 0.8173, 1.4558,
// 1.6289, 1.4497 and 1.3262 mW/lm, published to 4 decimals).

#include <gtest/gtest.h>

#include <cmath>

#include "core/scene/scene_parser.h"
#include "spectral/alpha_opic.h"
#include "spectral/data_directory.h"
#include "spectral/colorimetry.h"
#include "spectral/input_error.h"
#include "spectral/spectrum_integral.h"
#include "support/alpha_opic_fixtures.h"
#include "support/builtin_catalog.h"

namespace phosphor {
namespace {

std::string sceneWithSensors(const std::string& sensors) {
  return R"({"camera": {"position": [0, 1, 5], "look_at": [0, 1, 0]},
  "shapes": [{"type": "rectangle", "width": 2, "height": 2, "emission": {"spectrum": "D65", "luminance": 100}}],
  "sensors": )" + sensors + "}";
}

SceneDescription parse(const std::string& sensors) {
  return parseSceneText(sceneWithSensors(sensors), "scene.json", ".", test::builtinCatalog());
}

TEST(IrradianceSensors, PointsAndGridsAreRead) {
  SceneDescription d = parse(R"({"spp": 256, "spectral_bins": {"count": 8, "range": [400, 720]},
    "points": [{"name": "eye", "position": [0, 1.2, 0.5], "normal": [0, 0, -2]}],
    "grids": [{"name": "desk", "center": [0, 0.75, 0], "normal": [0, 1, 0], "size": [1.6, 0.8],
               "spacing": 0.2, "width_axis": [1, 0, 0]}]})");
  const IrradianceSensorsDesc& s = d.sensors;
  EXPECT_EQ(s.spp, 256);
  EXPECT_EQ(s.spectralBins, 8);
  EXPECT_EQ(s.spectralLo, 400.0);
  ASSERT_EQ(s.points.size(), 1u);
  EXPECT_EQ(s.points[0].name, "eye");
  EXPECT_FLOAT_EQ(s.points[0].normal.z, -1.0f);
  ASSERT_EQ(s.grids.size(), 1u);
  const IrradianceGridDesc& g = s.grids[0];
  EXPECT_EQ(g.columns, 8);
  EXPECT_EQ(g.rows, 4);
  std::vector<Vec3> p = g.points();
  ASSERT_EQ(p.size(), 32u);
  // Cell centres: the first at a corner cell, rows along the width axis.
  EXPECT_NEAR(p[0].x, -0.7f, 1e-6f);
  EXPECT_NEAR(p[0].y, 0.75f, 1e-6f);
  EXPECT_NEAR(std::abs(p[0].z), 0.3f, 1e-6f);
  EXPECT_NEAR(p[1].x - p[0].x, 0.2f, 1e-6f);
  EXPECT_NEAR(p[1].z, p[0].z, 1e-6f);
  EXPECT_NEAR(std::abs(p[8].z - p[0].z), 0.2f, 1e-6f);
}

TEST(IrradianceSensors, BadBlocksNameTheirLine) {
  struct Case {
    const char* sensors;
    const char* fragment;
  };
  const Case cases[] = {
      {R"({})", "has no points and no grids"},
      {R"({"points": [{"name": "a", "position": [0, 0, 0]}]})", "has no \"normal\""},
      {R"({"points": [{"name": "a", "position": [0, 0, 0], "normal": [0, 0, 0]}]})", "must not be zero"},
      {R"({"points": [{"name": "a", "position": [0, 0, 0], "normal": [0, 1, 0]},
                      {"name": "a", "position": [1, 0, 0], "normal": [0, 1, 0]}]})", "used twice"},
      {R"({"grids": [{"name": "g", "center": [0, 0, 0], "normal": [0, 1, 0], "size": [1, 1]}]})",
       "has no \"spacing\""},
      {R"({"grids": [{"name": "g", "center": [0, 0, 0], "normal": [0, 1, 0], "size": [1, 1], "spacing": 2}]})",
       "larger than the grid"},
      {R"({"grids": [{"name": "g", "center": [0, 0, 0], "normal": [0, 1, 0], "size": [1, 1], "spacing": 0.1,
                      "width_axis": [0, 2, 0]}]})", "lies along the normal"},
      {R"({"points": [{"name": "a", "position": [0, 0, 0], "normal": [0, 1, 0], "colour": 1}]})",
       "unknown key 'colour'"},
      {R"({"spp": 0, "points": [{"name": "a", "position": [0, 0, 0], "normal": [0, 1, 0]}]})", "spp"},
  };
  for (const Case& c : cases) {
    try {
      parse(c.sensors);
      ADD_FAILURE() << "accepted: " << c.sensors;
    } catch (const InputError& e) {
      std::string what = e.what();
      EXPECT_NE(what.find("scene.json:"), std::string::npos) << what;
      EXPECT_NE(what.find(c.fragment), std::string::npos) << what;
    }
  }
}

TEST(AlphaOpic, DaylightEfficaciesOfD65MatchCieS026) {
  SpectrumCatalog catalog = SpectrumCatalog::load(dataDirectory());
  Sensor lighting = lightingSensor(catalog);
  std::array<double, 5> k = alphaOpicDaylightEfficacy(lighting, catalog);
  const double table4[5] = {0.8173e-3, 1.4558e-3, 1.6289e-3, 1.4497e-3, 1.3262e-3};
  for (int a = 0; a < 5; ++a) EXPECT_NEAR(k[a], table4[a], 0.6e-7) << kAlphaOpicChannels[a];
  EXPECT_EQ(lighting.channels()[0].name, "photopic");
}

// α-opic EDI over illuminance of A and FL12 from the shipped tables, by
// exact integration, against luxpy's (an independent CIE S 026
// implementation with its own tables; see the fixture's note on F12).
TEST(AlphaOpic, DaylightEfficacyRatiosMatchLuxpy) {
  SpectrumCatalog catalog = SpectrumCatalog::load(dataDirectory());
  Sensor lighting = lightingSensor(catalog);
  std::array<double, 5> k = alphaOpicDaylightEfficacy(lighting, catalog);
  struct Case {
    const char* illuminant;
    const std::array<double, 5>& expected;
    double tolerance;  // relative
  };
  for (const Case& c : {Case{"A", test::kLuxpyDerA, 3e-4}, Case{"FL12", test::kLuxpyDerF12, 5e-3}}) {
    SpectrumTable s = catalog.loadSpectrum(c.illuminant);
    double ev = kKm * integrateProduct(s, lighting.channels()[lighting.find("photopic")].response);
    for (int a = 0; a < 5; ++a) {
      double der = integrateProduct(s, lighting.channels()[lighting.find(kAlphaOpicChannels[a])].response) / ev / k[a];
      EXPECT_NEAR(der, c.expected[a], c.tolerance * c.expected[a]) << c.illuminant << " " << kAlphaOpicChannels[a];
    }
  }
}

}  // namespace
}  // namespace phosphor
