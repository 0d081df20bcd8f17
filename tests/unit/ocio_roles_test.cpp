// OpenColorIO configs found by roles and defaults: Phosphor's own config,
// the ACES CG and studio configs of the OpenColorIO project (whose display
// is 'sRGB - Display' and whose CIE-XYZ-D65 is display-referred), and a
// config without roles, which falls back to Phosphor's names. A preview
// through the studio config's defaults equals the one through Phosphor's
// config's, to an 8-bit step: both are the ACES 1.0 SDR video output
// transform on an sRGB display.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/output/color_preview.h"
#include "core/output/exr_layers.h"
#include "core/output/ocio_roles.h"
#include "core/render/shared/ocio_files.h"
#include "spectral/data_directory.h"
#include "support/temp_folder.h"

namespace phosphor {
namespace {

std::filesystem::path acesConfig(const char* which) {
  return dataDirectory() / "ocio" / "aces" / (std::string(which) + "-config-v1.0.0_aces-v1.3_ocio-v2.1.ocio");
}

TEST(OcioRoles, AcesConfigsAreFoundByRolesAndDefaults) {
  for (const char* which : {"cg", "studio"}) {
    SCOPED_TRACE(which);
    auto path = acesConfig(which);
    auto config = loadOcioConfig(path);
    EXPECT_EQ(filmXyzSpace(config, path), "CIE-XYZ-D65");
    EXPECT_EQ(sceneLinearSpace(config, path), "ACEScg");
    std::string display = defaultDisplay(config, path);
    EXPECT_EQ(display, "sRGB - Display");
    EXPECT_EQ(defaultView(config, path, display), "ACES 1.0 - SDR Video");
  }
  auto path = dataDirectory() / "ocio" / "config.ocio";
  auto config = loadOcioConfig(path);
  EXPECT_EQ(defaultDisplay(config, path), "sRGB");
  EXPECT_EQ(defaultView(config, path, "sRGB"), "ACES 1.0 - SDR Video");
}

// Phosphor's config with its roles section cut out (its file rule, which
// names the default role, then names a space).
std::string withoutRoles() {
  std::ifstream in(dataDirectory() / "ocio" / "config.ocio");
  std::stringstream out;
  std::string line;
  bool skipping = false;
  while (std::getline(in, line)) {
    if (line == "roles:") skipping = true;
    else if (skipping && !line.empty() && line[0] != ' ') skipping = false;
    if (auto at = line.find("colorspace: default"); at != std::string::npos) line.replace(at, 19, "colorspace: ACEScg");
    if (!skipping) out << line << "\n";
  }
  return out.str();
}

TEST(OcioRoles, ConfigWithoutRolesFallsBackToPhosphorsNames) {
  testing_support::TempFolder dir;
  auto path = dir.path() / "no-roles.ocio";
  std::ofstream(path) << withoutRoles();
  auto config = loadOcioConfig(path);
  EXPECT_FALSE(config->hasRole("scene_linear"));
  EXPECT_EQ(filmXyzSpace(config, path), "CIE-XYZ-D65");
  EXPECT_EQ(sceneLinearSpace(config, path), "ACEScg");

  std::string renamed = withoutRoles();
  for (std::string from : {"name: CIE-XYZ-D65", "name: ACEScg", "colorspace: ACEScg"})
    for (auto at = renamed.find(from); at != std::string::npos; at = renamed.find(from))
      renamed.replace(at, from.size(), from.substr(0, from.find(':') + 2) + "Renamed " + from.substr(from.find(':') + 2, 3));
  auto bare = dir.path() / "renamed.ocio";
  std::ofstream(bare) << renamed;
  auto other = loadOcioConfig(bare);
  try {
    filmXyzSpace(other, bare);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bare.string() + ": the config has no role 'cie_xyz_d65_interchange' and no "
                                                         "colour space 'CIE-XYZ-D65'"),
              std::string::npos)
        << e.what();
  }
}

Film xyzFilm() {
  // Grey, a saturated red and a bright cyan, in absolute XYZ (cd/m²).
  Film f(3, 1, {"X", "Y", "Z"});
  const double v[3][3] = {{0.18 * 0.9505, 0.18, 0.18 * 1.089}, {0.41, 0.21, 0.02}, {2.0, 3.1, 4.5}};
  for (int x = 0; x < 3; ++x) f.add(x, 0, v[x]);
  return f;
}

TEST(OcioRoles, StudioConfigDefaultsGiveThePreviewAndLayersOfPhosphorsConfig) {
  PreviewOptions ours, studio;
  ours.stops = studio.stops = 0.0;
  studio.config = acesConfig("studio");
  PreviewTransform t = previewTransform(studio);
  EXPECT_EQ(t.display, "sRGB - Display");
  EXPECT_EQ(t.view, "ACES 1.0 - SDR Video");
  std::vector<float> a = previewPixels(xyzFilm(), ours), b = previewPixels(xyzFilm(), studio);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 0.5 / 255) << i;

  ExrColorOptions exrOurs, exrStudio;
  exrStudio.config = acesConfig("studio");
  ExrImage x = exrImageFromFilm(xyzFilm(), exrOurs), y = exrImageFromFilm(xyzFilm(), exrStudio);
  ASSERT_EQ(x.channels, y.channels);
  for (std::size_t i = 0; i < x.pixels.size(); ++i) EXPECT_NEAR(x.pixels[i], y.pixels[i], 1e-5 * (1 + std::abs(x.pixels[i])));
  EXPECT_EQ(*x.chromaticities, *y.chromaticities);
}

}  // namespace
}  // namespace phosphor
