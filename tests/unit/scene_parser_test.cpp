// Valid scene files: every section read into the SceneDescription, the
// defaults, relative paths, and the IOR forms.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/scene/emission_value.h"
#include "core/scene/ior_value.h"
#include "core/scene/scene_parser.h"
#include "spectral/data_directory.h"
#include "spectral/input_error.h"
#include "support/temp_folder.h"

namespace phosphor {
namespace {

const SpectrumCatalog& catalog() {
  static const SpectrumCatalog c = SpectrumCatalog::load(dataDirectory());
  return c;
}

const char* kFullScene = R"({
  "camera": {"type": "thin_lens", "position": [0, 1, 6], "look_at": [0, 1, 0], "up": [0, 1, 0],
             "fov": 39.3, "resolution": [640, 480], "crop": [10, 20, 300, 400],
             "aperture_radius": 0.01, "focus_distance": 5, "sensor": "cie1964-10", "exposure": 2},
  "render": {"spp": 128, "max_depth": 8, "seed": 4000000000, "integrator": "path",
             "wavelengths": "cmis", "dispersion": "terminate"},
  "materials": {
    "white": {"type": "diffuse", "reflectance": {"rgb": [0.7, 0.7, 0.7]}, "two_sided": true},
    "gold": {"type": "conductor", "eta": "spectra/gold_eta.csv", "k": 3.0, "roughness": 0.1},
    "glass": {"type": "dielectric", "ior": {"sellmeier": {"B": [1.03961212, 0.231792344, 1.01046945],
                                                          "C": [0.00600069867, 0.0200179144, 103.560653]}}}
  },
  "shapes": [
    {"type": "mesh", "file": "meshes/bunny.obj", "material": "gold",
     "transform": [{"scale": 0.5}, {"translate": [0, 1, 0]}]},
    {"type": "rectangle", "width": 2, "height": 3, "material": "white", "flip_normals": true},
    {"type": "box", "size": [1, 2, 3], "material": "glass"},
    {"type": "disk", "radius": 0.25,
     "emission": {"spectrum": "FL11", "luminance": 1000, "two_sided": true}},
    {"type": "sphere", "radius": 0.5, "material": "white",
     "emission": {"spectrum": {"blackbody": 2700}, "flux_lm": 1700}}
  ],
  "lights": [
    {"type": "point", "position": [1, 2, 3], "emission": {"spectrum": "sodium-lps", "intensity_cd": 100}},
    {"type": "spot", "position": [0, 4, 0], "look_at": [0, 0, 0], "cone_angle": 40,
     "emission": {"spectrum": "D65", "scale": 0.5}},
    {"type": "spot", "position": [0, 4, 0], "direction": [0, 0, -2], "cone_angle": 20, "falloff_start": 10,
     "emission": {"spectrum": "LED-B1", "flux_lm": 800}}
  ]
})";

class SceneParser : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.write("scenes/meshes/bunny.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    dir_.write("scenes/spectra/gold_eta.csv", "wavelength_nm,value\n300,1.2\n900,0.2\n");
  }
  testing_support::TempFolder dir_;
};

TEST_F(SceneParser, ReadsEverySection) {
  std::filesystem::path file = dir_.write("scenes/full.json", kFullScene);
  SceneDescription s = parseSceneFile(file, catalog());
  EXPECT_EQ(s.file, file);

  const CameraDesc& c = s.camera;
  EXPECT_EQ(c.type, CameraDesc::Type::kThinLens);
  EXPECT_EQ(c.position, Vec3(0, 1, 6));
  EXPECT_EQ(c.lookAt, Vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(c.fovDeg, 39.3f);
  EXPECT_EQ(c.width, 640);
  EXPECT_EQ(c.height, 480);
  EXPECT_EQ(c.crop, (std::array<int, 4>{10, 20, 300, 400}));
  EXPECT_FLOAT_EQ(c.apertureRadius, 0.01f);
  EXPECT_FLOAT_EQ(c.focusDistance, 5.0f);
  EXPECT_DOUBLE_EQ(c.exposure, 2.0);
  EXPECT_EQ(c.where.line, 2);
  EXPECT_EQ(s.sensor.name(), "CIE1964-10");
  EXPECT_EQ(s.sensor.channels()[1].name, "Y");

  EXPECT_EQ(s.render.spp, 128);
  EXPECT_EQ(s.render.maxDepth, 8);
  EXPECT_EQ(s.render.seed, 4000000000u);
  EXPECT_EQ(s.render.wavelengths, WavelengthSampling::kCmis);
  EXPECT_EQ(s.render.dispersion, DispersionMode::kTerminateSecondary);

  ASSERT_EQ(s.materials.size(), 3u);
  EXPECT_EQ(s.materials[0].name, "white");  // file order
  EXPECT_TRUE(s.materials[0].twoSided);
  const auto& white = std::get<DiffuseDesc>(s.materials[0].model);
  EXPECT_NEAR(white.reflectance.eval(550.0), 0.7, 1e-6);  // a grey upsamples to a flat sigmoid
  const auto& gold = std::get<ConductorDesc>(s.materials[1].model);
  EXPECT_DOUBLE_EQ(gold.eta.eval(600.0), 0.7);
  EXPECT_DOUBLE_EQ(gold.k.eval(600.0), 3.0);
  EXPECT_FLOAT_EQ(gold.roughness, 0.1f);
  const auto& glass = std::get<DielectricDesc>(s.materials[2].model);
  // Schott N-BK7: n_d = 1.5168 at 587.56 nm.
  EXPECT_NEAR(evalIor(std::get<SellmeierIor>(glass.ior), 587.56), 1.5168, 1e-4);
  EXPECT_EQ(s.materials[2].where.line, 10);

  ASSERT_EQ(s.shapes.size(), 5u);
  const auto& mesh = std::get<MeshFileShape>(s.shapes[0].geometry);
  EXPECT_EQ(mesh.file, (dir_.path() / "scenes" / "meshes" / "bunny.obj").lexically_normal());
  EXPECT_TRUE(mesh.file.is_absolute());
  EXPECT_EQ(s.shapes[0].material, 1);
  Vec4 p = s.shapes[0].toWorld * Vec4(2, 0, 0, 1);  // scale 0.5 first, then up by 1
  EXPECT_FLOAT_EQ(p.x, 1.0f);
  EXPECT_FLOAT_EQ(p.y, 1.0f);
  EXPECT_EQ(s.shapes[0].where.line, 14);
  const auto& rect = std::get<RectangleShape>(s.shapes[1].geometry);
  EXPECT_FLOAT_EQ(rect.width, 2.0f);
  EXPECT_FLOAT_EQ(rect.height, 3.0f);
  EXPECT_TRUE(s.shapes[1].flipNormals);
  EXPECT_EQ(std::get<BoxShape>(s.shapes[2].geometry).size, Vec3(1, 2, 3));
  EXPECT_EQ(s.shapes[2].material, 2);
  EXPECT_FLOAT_EQ(std::get<DiskShape>(s.shapes[3].geometry).radius, 0.25f);
  EXPECT_EQ(s.shapes[3].material, -1);  // an emitter without a material
  ASSERT_TRUE(s.shapes[3].emission.has_value());
  EXPECT_EQ(s.shapes[3].emission->unit, EmissionUnit::kLuminance);
  EXPECT_DOUBLE_EQ(s.shapes[3].emission->amount, 1000.0);
  EXPECT_TRUE(s.shapes[3].emission->twoSided);
  EXPECT_EQ(s.shapes[3].emission->spectrum.name(), "FL11");
  EXPECT_EQ(s.shapes[4].emission->unit, EmissionUnit::kLuminousFlux);
  EXPECT_FALSE(s.shapes[4].emission->twoSided);

  ASSERT_EQ(s.pointLights.size(), 1u);
  EXPECT_EQ(s.pointLights[0].position, Vec3(1, 2, 3));
  EXPECT_EQ(s.pointLights[0].emission.unit, EmissionUnit::kLuminousIntensity);
  ASSERT_EQ(s.spotLights.size(), 2u);
  EXPECT_EQ(s.spotLights[0].direction, Vec3(0, -1, 0));
  EXPECT_FLOAT_EQ(s.spotLights[0].coneAngleDeg, 40.0f);
  EXPECT_FLOAT_EQ(s.spotLights[0].falloffStartDeg, 25.0f);
  EXPECT_EQ(s.spotLights[0].emission.unit, EmissionUnit::kRadiometric);
  EXPECT_DOUBLE_EQ(s.spotLights[0].emission.amount, 0.5);
  EXPECT_EQ(s.spotLights[1].direction, Vec3(0, 0, -1));  // normalised
  EXPECT_FLOAT_EQ(s.spotLights[1].falloffStartDeg, 10.0f);
}

TEST_F(SceneParser, DefaultsForEverythingOptional) {
  SceneDescription s = parseSceneText(
      R"({"camera": {}, "shapes": [{"type": "sphere", "emission": {"spectrum": "D65", "scale": 1}}]})",
      "mini.json", dir_.path(), catalog());
  EXPECT_EQ(s.file, "mini.json");
  EXPECT_EQ(s.camera.type, CameraDesc::Type::kPinhole);
  EXPECT_EQ(s.camera.lookAt, Vec3(0, 0, -1));
  EXPECT_FLOAT_EQ(s.camera.fovDeg, 40.0f);
  EXPECT_EQ(s.camera.width, 512);
  EXPECT_EQ(s.camera.crop, (std::array<int, 4>{0, 0, 0, 0}));
  EXPECT_EQ(s.sensor.name(), "CIE1931-2");
  ASSERT_EQ(s.sensor.size(), 3u);
  EXPECT_EQ(s.sensor.channels()[0].name, "X");
  EXPECT_EQ(s.render.spp, 64);
  EXPECT_EQ(s.render.maxDepth, 16);
  EXPECT_EQ(s.render.seed, 0u);
  EXPECT_EQ(s.render.integrator, IntegratorKind::kPath);
  EXPECT_EQ(s.render.wavelengths, WavelengthSampling::kCmis);
  EXPECT_EQ(s.render.dispersion, DispersionMode::kMis);
  EXPECT_TRUE(s.materials.empty());
  EXPECT_FLOAT_EQ(std::get<SphereShape>(s.shapes[0].geometry).radius, 1.0f);
  EXPECT_EQ(s.shapes[0].toWorld, Mat4(1.0f));
  EXPECT_TRUE(s.pointLights.empty());
}

TEST_F(SceneParser, IorFormsMapToIorDesc) {
  auto iorOf = [&](const std::string& ior) {
    SceneDescription s = parseSceneText(
        R"({"camera": {}, "materials": {"g": {"type": "dielectric", "ior": )" + ior +
            R"(}}, "shapes": [{"type": "sphere", "material": "g"}]})",
        "ior.json", dir_.path(), catalog());
    return std::get<DielectricDesc>(s.materials[0].model).ior;
  };
  EXPECT_DOUBLE_EQ(std::get<double>(iorOf("1.33")), 1.33);
  CauchyIor cauchy = std::get<CauchyIor>(iorOf(R"({"cauchy": [1.5046, 0.0042]})"));
  EXPECT_DOUBLE_EQ(cauchy.a, 1.5046);
  EXPECT_DOUBLE_EQ(cauchy.b, 0.0042);
  EXPECT_DOUBLE_EQ(cauchy.c, 0.0);
  EXPECT_NEAR(evalIor(cauchy, 500.0), 1.5046 + 0.0042 / 0.25, 1e-12);
  EXPECT_DOUBLE_EQ(std::get<CauchyIor>(iorOf(R"({"cauchy": [1.5, 0.004, 0.0001]})")).c, 0.0001);
  SpectrumTable table = std::get<SpectrumTable>(iorOf(R"({"table": [[300, 1.6], [900, 1.5]]})"));
  EXPECT_NEAR(table.eval(600.0), 1.55, 1e-12);
  EXPECT_DOUBLE_EQ(std::get<SpectrumTable>(iorOf(R"({"table": 1.4})")).eval(500.0), 1.4);
  EXPECT_DOUBLE_EQ(std::get<double>(DielectricDesc{}.ior), 1.5);
}

TEST_F(SceneParser, MissingIorMeansTheDefaultGlass) {
  SceneDescription s = parseSceneText(
      R"({"camera": {}, "materials": {"g": {"type": "dielectric"}}, "shapes": [{"type": "sphere", "material": "g"}]})",
      "glass.json", dir_.path(), catalog());
  EXPECT_DOUBLE_EQ(std::get<double>(std::get<DielectricDesc>(s.materials[0].model).ior), 1.5);
}

}  // namespace
}  // namespace phosphor

namespace phosphor {
namespace {

TEST_F(SceneParser, ASensorListAddsExtraChannels) {
  SceneDescription s = parseSceneText(
      R"({"camera": {"sensor": ["CIE1931-2", "alpha-opic", "V'"]},
          "shapes": [{"type": "sphere", "emission": {"spectrum": "D65", "scale": 1}}]})",
      "multi.json", dir_.path(), catalog());
  ASSERT_EQ(s.sensor.size(), 9u);
  EXPECT_EQ(s.sensor.channels()[1].name, "Y");
  EXPECT_EQ(s.sensor.channels()[7].name, "melanopic");
  EXPECT_EQ(s.sensor.channels()[8].name, "scotopic");
  EXPECT_DOUBLE_EQ(s.sensor.channels()[1].scale, 683.002);
  EXPECT_DOUBLE_EQ(s.sensor.channels()[7].scale, 1.0);
  EXPECT_DOUBLE_EQ(s.sensor.channels()[8].scale, 1700.06);
}

TEST_F(SceneParser, ASensorListWithClashingChannelsIsAnError) {
  try {
    parseSceneText(R"({"camera": {
  "sensor": ["CIE1931-2", "CIE1964-10"]},
  "shapes": [{"type": "sphere", "emission": {"spectrum": "D65", "scale": 1}}]})",
                   "clash.json", dir_.path(), catalog());
    FAIL();
  } catch (const InputError& e) {
    std::string what = e.what();
    EXPECT_EQ(what.rfind("clash.json:2: ", 0), 0u) << what;
    EXPECT_NE(what.find("appears twice"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace phosphor

namespace phosphor {
namespace {

TEST(SceneParserLuminaires, PhotometryAimsAndAmounts) {
  testing_support::TempFolder dir;
  std::filesystem::copy_file(std::filesystem::path(PHOSPHOR_SOURCE_DATA_DIR) / "photometry" / "downlight.ies",
                             std::filesystem::path(dir.path()) / "downlight.ies");
  SceneDescription s = parseSceneText(R"({"camera": {}, "shapes": [
      {"type": "disk", "radius": 0.075, "emission": {"spectrum": "LED-B3", "photometry": "downlight.ies"}}],
    "lights": [
      {"type": "point", "position": [0, 3, 0], "emission": {"spectrum": "LED-B3", "photometry": "downlight.ies"}},
      {"type": "point", "position": [0, 3, 0], "look_at": [0, 3, 5], "c0": [1, 1, 0],
       "emission": {"spectrum": "LED-B3", "photometry": "downlight.ies", "flux_lm": 900}},
      {"type": "spot", "position": [0, 3, 0], "direction": [1, 0, 0],
       "emission": {"spectrum": "LED-B3", "photometry": "downlight.ies", "multiplier": 0.5}}]})",
                                      "lum.json", dir.path(), catalog());
  ASSERT_EQ(s.pointLights.size(), 2u);
  const PointLightDesc& hanging = s.pointLights[0];
  ASSERT_TRUE(hanging.emission.photometry.has_value());
  EXPECT_EQ(hanging.emission.unit, EmissionUnit::kMultiplier);
  EXPECT_DOUBLE_EQ(hanging.emission.amount, 1.0);
  EXPECT_EQ(hanging.aim.nadir, Vec3(0, -1, 0));
  EXPECT_EQ(hanging.aim.c0, Vec3(1, 0, 0));
  EXPECT_NEAR(hanging.emission.photometry->table->luminousFlux(), 1700.81, 0.01);
  // look_at along +z; c0 (1, 1, 0) has no z part, so it is only normalised.
  const PointLightDesc& aimed = s.pointLights[1];
  EXPECT_EQ(aimed.emission.unit, EmissionUnit::kLuminousFlux);
  EXPECT_EQ(aimed.aim.nadir, Vec3(0, 0, 1));
  EXPECT_NEAR(aimed.aim.c0.x, std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(aimed.aim.c0.y, std::sqrt(0.5f), 1e-6f);
  // A spot along +x: the default C0 (+x) is along the nadir, so +z.
  ASSERT_EQ(s.spotLights.size(), 1u);
  EXPECT_EQ(s.spotLights[0].emission.unit, EmissionUnit::kMultiplier);
  EXPECT_DOUBLE_EQ(s.spotLights[0].emission.amount, 0.5);
  EXPECT_EQ(s.spotLights[0].aim.c0, Vec3(0, 0, 1));
  ASSERT_TRUE(s.shapes[0].emission->photometry.has_value());
  // The file is an input of the scene (hashed for resume and merge).
  EXPECT_EQ(std::count(s.inputFiles.begin(), s.inputFiles.end(),
                       (std::filesystem::path(dir.path()) / "downlight.ies").lexically_normal()),
            1);
}

// Light groups (README "Light groups"): the name each emission gives, the
// default for the rest, and the scene's names in the order the render core
// builds its lights (shapes, then point lights, then spot lights).
TEST_F(SceneParser, LightGroupsInTheOrderTheLightsAreBuilt) {
  SceneDescription s = parseSceneText(
      R"({"camera": {},
          "lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0], "emission": {"spectrum": "D65", "scale": 1, "group": "reading-lamp"}},
                     {"type": "point", "position": [0, 2, 0], "emission": {"spectrum": "D65", "scale": 1, "group": "desk_2"}},
                     {"type": "point", "position": [0, 3, 0], "emission": {"spectrum": "D65", "scale": 1}}],
          "shapes": [{"type": "sphere", "emission": {"spectrum": "D65", "scale": 1, "group": "window"}},
                     {"type": "sphere", "emission": {"spectrum": "D65", "scale": 1, "group": "desk_2"}}]})",
      "groups.json", dir_.path(), catalog());
  EXPECT_EQ(s.shapes[0].emission->group, "window");
  EXPECT_EQ(s.pointLights[1].emission.group, kDefaultLightGroup);
  EXPECT_EQ(lightGroupNames(s), (std::vector<std::string>{"window", "desk_2", "default", "reading-lamp"}));
  SceneDescription none = parseSceneText(R"({"camera": {}, "materials": {"m": {"type": "diffuse", "reflectance": 0.5}},
                                              "shapes": [{"type": "sphere", "material": "m"}]})", "dark.json",
                                         dir_.path(), catalog());
  EXPECT_EQ(lightGroupNames(none), (std::vector<std::string>{"default"}));
}

TEST_F(SceneParser, ALightGroupNameMustNameChannels) {
  auto errorOf = [&](const std::string& group) -> std::string {
    try {
      parseSceneText(R"({"camera": {}, "shapes": [{"type": "sphere", "emission": {"spectrum": "D65", "scale": 1,
                         "group": )" + group + "}}]}",
                     "bad-group.json", dir_.path(), catalog());
    } catch (const InputError& e) {
      return e.what();
    }
    return "accepted";
  };
  for (const char* bad : {R"("desk.left")", R"("")", R"("a b")", R"("lamp/1")", R"("ümlaut")",
                          R"("abcdefghijklmnopqrstuvwxyz0123456")"})
    EXPECT_NE(errorOf(bad).find("bad-group.json:2: key 'group': "), std::string::npos) << bad << ": " << errorOf(bad);
  EXPECT_NE(errorOf("3").find("key 'group' must be a light group name (a string), found the number 3"), std::string::npos)
      << errorOf("3");
  EXPECT_EQ(errorOf(R"("abcdefghijklmnopqrstuvwxyz012345")"), "accepted");  // 32 characters
  EXPECT_TRUE(isLightGroupName("Desk-2_b"));
  EXPECT_FALSE(isLightGroupName("desk.2"));
}

}  // namespace
}  // namespace phosphor
