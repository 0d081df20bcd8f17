// The EXR's layers: R, G, B through OpenColorIO (D65 white is (1, 1, 1) in
// ACEScg and in linear Rec.709, to 1e-4), absolute XYZ and Y kept exactly,
// other sensors' channels as they are, and unknown colour spaces an error
// listing the valid ones. The header's chromaticities are tested in
// exr_rgb_space_test.cpp.

#include <gtest/gtest.h>

#include "core/output/exr_layers.h"

namespace phosphor {
namespace {

// D65 as RGB colour spaces define it, x = 0.3127, y = 0.3290 (ITU-R BT.709).
constexpr double kD65X = 0.3127 / 0.3290, kD65Z = (1.0 - 0.3127 - 0.3290) / 0.3290;

Film whiteFilm(double luminance) {
  Film f(2, 1, {"X", "Y", "Z"});
  double v[3] = {kD65X * luminance, luminance, kD65Z * luminance};
  f.add(0, 0, v);
  f.add(1, 0, v);
  return f;
}

TEST(ExrLayers, D65WhiteIsRgbWhiteInAcescgAndRec709) {
  for (const char* space : {"ACEScg", "Linear Rec.709 (sRGB)"}) {
    ExrColorOptions o;
    o.colorspace = space;
    ExrImage img = exrImageFromFilm(whiteFilm(1.0), o);
    ASSERT_EQ(img.channels, (std::vector<std::string>{"R", "G", "B", "XYZ.X", "XYZ.Y", "XYZ.Z"}));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(img.pixels[c], 1.0f, 1e-4f) << space;
    ASSERT_TRUE(img.chromaticities);
  }
}

TEST(ExrLayers, AbsoluteXyzAndLuminanceAreKeptExactly) {
  ExrImage img = exrImageFromFilm(whiteFilm(250.0), ExrColorOptions{});
  EXPECT_FLOAT_EQ(img.pixels[3], float(kD65X * 250.0));
  EXPECT_FLOAT_EQ(img.pixels[4], 250.0f);
  EXPECT_FLOAT_EQ(img.pixels[6], 250.0f);  // Y, in cd/m²
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(img.pixels[c], 250.0f, 250.0f * 1e-4f);  // linear in scale
}

TEST(ExrLayers, OtherSensorsKeepTheirChannels) {
  Film f(1, 1, {"s_cone", "melanopic"});
  double v[2] = {1.5, 2.5};
  f.add(0, 0, v);
  ExrImage img = exrImageFromFilm(f, ExrColorOptions{});
  EXPECT_EQ(img.channels, f.channels());
  EXPECT_FALSE(img.chromaticities);
  EXPECT_FLOAT_EQ(img.pixels[1], 2.5f);
}

TEST(ExrLayers, UnknownColourSpaceListsTheValidOnes) {
  ExrColorOptions o;
  o.colorspace = "Rec.2020";
  try {
    validateExrColorOptions(o);
    FAIL();
  } catch (const std::runtime_error& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("no colour space 'Rec.2020'"), std::string::npos) << what;
    EXPECT_NE(what.find("ACEScg"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace phosphor

#include <OpenColorIO/OpenColorIO.h>

#include "spectral/data_directory.h"

namespace phosphor {
namespace {

// The config's conversions round-trip: CIE-XYZ-D65 → each scene-linear
// space → CIE-XYZ-D65 returns the colour to 1e-5 relative.
TEST(ExrLayers, ConversionsRoundTrip) {
  namespace OCIO = OCIO_NAMESPACE;
  auto config = OCIO::Config::CreateFromFile((dataDirectory() / "ocio" / "config.ocio").c_str());
  const float colours[4][3] = {{0.95f, 1.0f, 1.09f}, {0.2f, 0.1f, 0.05f}, {12.0f, 30.0f, 4.0f}, {0.01f, 0.02f, 0.3f}};
  for (const char* space : {"ACEScg", "ACES2065-1", "Linear Rec.709 (sRGB)"}) {
    auto there = config->getProcessor("CIE-XYZ-D65", space)->getDefaultCPUProcessor();
    auto back = config->getProcessor(space, "CIE-XYZ-D65")->getDefaultCPUProcessor();
    for (const auto& c : colours) {
      float v[3] = {c[0], c[1], c[2]};
      there->applyRGB(v);
      back->applyRGB(v);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(v[k], c[k], 1e-5f * std::max(1.0f, c[k])) << space;
    }
  }
}

}  // namespace
}  // namespace phosphor
