// Diffuse image textures (core/render/materials/texture.h, diffuse.h): 8-bit PNGs
// are sRGB-decoded by OpenColorIO, EXRs are linear; the reflectance of a
// texel is the basis combination of its linear colour; uv (0, 0) is the
// bottom-left of the image and lookups wrap; $OCIO chooses the decoding
// config; unreadable files are InputErrors at the material's scene line. Images are written with
// OpenImageIO into each test's temp folder.

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/render/materials/material.h"
#include "spectral/data_directory.h"
#include "spectral/input_error.h"
#include "support/material_fixtures.h"
#include "support/temp_folder.h"

namespace phosphor {
namespace {

using testing_support::TempFolder;

const SrgbBasis& basis() {
  static const SrgbBasis b = SrgbBasis::load(SpectrumCatalog::load(dataDirectory()));
  return b;
}

// The sRGB decoding curve of IEC 61966-2-1, for checking OpenColorIO's result.
double srgbToLinear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

// Rows top to bottom, as images are stored.
template <class T>
std::filesystem::path writeImage(const std::filesystem::path& path, int width, int height,
                                 int channels, const std::vector<T>& pixels, OIIO::TypeDesc type) {
  auto out = OIIO::ImageOutput::create(path.string());
  EXPECT_TRUE(out) << OIIO::geterror();
  OIIO::ImageSpec spec(width, height, channels, type);
  EXPECT_TRUE(out->open(path.string(), spec));
  EXPECT_TRUE(out->write_image(type, pixels.data()));
  EXPECT_TRUE(out->close());
  return path;
}

MaterialDesc texturedDesc(const std::filesystem::path& file) {
  MaterialDesc d;
  d.name = "wood";
  d.where = {"scene.json", 7};
  d.model = DiffuseDesc{SpectrumTable(), TextureDesc{file, basis()}};
  return d;
}

void expectReflectance(const Material& m, Vec2 uv, const Vector3d& linear) {
  const DiffuseMaterial& d = std::get<DiffuseMaterial>(m.model());
  for (double l0 : {380.0, 452.5, 555.0, 611.0, 700.0}) {
    WavelengthSample lambda{{l0, l0 + 31.0, l0 + 77.0, l0 + 123.0}, {1, 1, 1, 1}};
    LaneSpectrum r = d.reflectance(ShadingPoint{uv}, lambda);
    for (int j = 0; j < kLanes; ++j)
      EXPECT_NEAR(r[j], basis().reflectance(linear, lambda.lambda[j]), 1e-6) << lambda.lambda[j];
    // And the BSDF is R/π cos θ_i with it.
    Vec3 wi = test::direction(30, 40), wo = test::direction(50, 200);
    LaneSpectrum f = d.eval(ShadingPoint{uv}, wo, wi, lambda);
    for (int j = 0; j < kLanes; ++j) EXPECT_NEAR(f[j], r[j] * wi.z / M_PI, 1e-6);
  }
}

TEST(Texture, ConstantSrgbPngIsDecodedByOcioAndBecomesTheBasisCombination) {
  TempFolder dir;
  const std::uint8_t c[3] = {128, 64, 200};
  std::vector<std::uint8_t> pixels;
  for (int i = 0; i < 4 * 4; ++i) pixels.insert(pixels.end(), c, c + 3);
  auto file = writeImage(dir.path() / "flat.png", 4, 4, 3, pixels, OIIO::TypeDesc::UINT8);
  Material m = makeMaterial(texturedDesc(file));
  const RgbTexture* t = std::get<DiffuseMaterial>(m.model()).texture();
  ASSERT_NE(t, nullptr);
  EXPECT_TRUE(t->decodedFromSrgb());
  EXPECT_EQ(t->width(), 4);
  Vector3d linear{srgbToLinear(128 / 255.0), srgbToLinear(64 / 255.0), srgbToLinear(200 / 255.0)};
  EXPECT_NEAR(linear[0], 0.2158605, 1e-7);
  for (Vec2 uv : {Vec2(0.5f), Vec2(0.01f, 0.99f), Vec2(-3.3f, 7.1f)}) {
    Vec3 rgb = t->rgb(uv);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(rgb[k], linear[static_cast<std::size_t>(k)], 1e-6);
    expectReflectance(m, uv, linear);
  }
}

TEST(Texture, FloatExrIsLinearAndOutOfRangeTexelsAreClamped) {
  TempFolder dir;
  std::vector<float> pixels;
  for (int i = 0; i < 2 * 2; ++i) pixels.insert(pixels.end(), {0.3f, 0.6f, 0.1f});
  auto file = writeImage(dir.path() / "flat.exr", 2, 2, 3, pixels, OIIO::TypeDesc::FLOAT);
  Material m = makeMaterial(texturedDesc(file));
  const RgbTexture* t = std::get<DiffuseMaterial>(m.model()).texture();
  EXPECT_FALSE(t->decodedFromSrgb());
  Vec3 rgb = t->rgb(Vec2(0.3f, 0.7f));
  EXPECT_FLOAT_EQ(rgb.x, 0.3f);
  EXPECT_FLOAT_EQ(rgb.y, 0.6f);
  EXPECT_FLOAT_EQ(rgb.z, 0.1f);
  expectReflectance(m, Vec2(0.3f, 0.7f), {0.3f, 0.6f, 0.1f});

  std::vector<float> hot;
  for (int i = 0; i < 2 * 2; ++i) hot.insert(hot.end(), {2.0f, -0.5f, 0.5f});
  Material h = makeMaterial(texturedDesc(writeImage(dir.path() / "hot.exr", 2, 2, 3, hot,
                                                    OIIO::TypeDesc::FLOAT)));
  expectReflectance(h, Vec2(0.5f), {1.0, 0.0, 0.5});
}

TEST(Texture, CheckerIsBottomLeftAtUvOriginAndWraps) {
  // 2×2, rows from the top: red, green / blue, white (8-bit, so exact texel
  // values survive decoding: 0 and 255 are 0 and 1).
  TempFolder dir;
  std::vector<std::uint8_t> pixels = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
  auto file = writeImage(dir.path() / "checker.png", 2, 2, 3, pixels, OIIO::TypeDesc::UINT8);
  std::shared_ptr<const RgbTexture> t = RgbTexture::load(file);
  auto expectColour = [&](Vec2 uv, Vec3 want) {
    Vec3 got = t->rgb(uv);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-6) << uv.x << ", " << uv.y;
  };
  expectColour({0.25f, 0.25f}, {0, 0, 1});  // bottom-left: blue
  expectColour({0.75f, 0.25f}, {1, 1, 1});  // bottom-right: white
  expectColour({0.25f, 0.75f}, {1, 0, 0});  // top-left: red
  expectColour({0.75f, 0.75f}, {0, 1, 0});  // top-right: green
  expectColour({1.25f, -0.75f}, {0, 0, 1}); // periodic
  expectColour({-0.25f, 2.75f}, {0, 1, 0});
  // Bilinear between texel centres: the middle is the mean of the four.
  expectColour({0.5f, 0.5f}, {0.5f, 0.5f, 0.5f});
}

TEST(Texture, NonSquareExrGreyAndAlpha) {
  TempFolder dir;
  // 4 wide, 1 high, one channel: u picks the column.
  std::vector<float> grey = {0.1f, 0.2f, 0.3f, 0.4f};
  auto g = RgbTexture::load(writeImage(dir.path() / "ramp.exr", 4, 1, 1, grey, OIIO::TypeDesc::FLOAT));
  EXPECT_EQ(g->width(), 4);
  EXPECT_EQ(g->height(), 1);
  for (int i = 0; i < 4; ++i) {
    Vec3 c = g->rgb({(i + 0.5f) / 4.0f, 0.5f});
    EXPECT_NEAR(c.x, grey[static_cast<std::size_t>(i)], 1e-6);
    EXPECT_EQ(c.x, c.y);
    EXPECT_EQ(c.x, c.z);
  }
  // RGBA with alpha 0: the colour is kept as stored (not premultiplied away).
  std::vector<std::uint8_t> rgba = {255, 255, 255, 0};
  auto a = RgbTexture::load(writeImage(dir.path() / "clear.png", 1, 1, 4, rgba, OIIO::TypeDesc::UINT8));
  EXPECT_NEAR(a->rgb({0.5f, 0.5f}).x, 1.0f, 1e-6);
}

// $OCIO chooses the config that decodes sRGB textures, as it does for the
// outputs: a copy of Phosphor's config whose sRGB curve has gamma 1.8
// instead of 2.4 decodes 200/255 with that curve. In a child process of its
// own (a death test re-executed), since the decoder is built once per process.
TEST(TextureDeathTest, SrgbPngIsDecodedWithTheConfigInOcio) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  TempFolder dir;
  std::ifstream in(dataDirectory() / "ocio" / "config.ocio");
  std::string config((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string curve = "gamma: 2.4, offset: 0.055";
  ASSERT_NE(config.find(curve), std::string::npos);
  config.replace(config.find(curve), curve.size(), "gamma: 1.8, offset: 0.055");
  std::filesystem::path configFile = dir.write("gamma18.ocio", config);
  const std::vector<std::uint8_t> pixel = {200, 200, 200};
  auto file = writeImage(dir.path() / "grey.png", 1, 1, 3, pixel, OIIO::TypeDesc::UINT8);
  const double want = std::pow((200 / 255.0 + 0.055) / 1.055, 1.8);
  EXPECT_EXIT(
      {
        ::setenv("OCIO", configFile.c_str(), 1);
        double got = RgbTexture::load(file)->rgb(Vec2(0.5f)).x;
        std::fprintf(stderr, "decoded %.7f, want %.7f\n", got, want);
        std::exit(std::abs(got - want) < 1e-5 ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "decoded");
}

// And its LUTs are checked before OpenColorIO opens them: one on /dev/zero
// is an error naming it, not a read that never ends.
TEST(TextureDeathTest, TheLutsOfTheConfigInOcioAreChecked) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  TempFolder dir;
  const std::vector<std::uint8_t> pixel = {200, 200, 200};
  auto file = writeImage(dir.path() / "grey.png", 1, 1, 3, pixel, OIIO::TypeDesc::UINT8);
  std::filesystem::path config =
      std::filesystem::path(PHOSPHOR_SOURCE_DATA_DIR) / ".." / "tests" / "bad_inputs" / "hostile" / "lut-is-device.ocio";
  EXPECT_EXIT(
      {
        ::setenv("OCIO", config.c_str(), 1);
        try {
          RgbTexture::load(file);
        } catch (const std::invalid_argument& e) {
          std::fprintf(stderr, "%s\n", e.what());
          std::exit(0);
        }
        std::exit(1);
      },
      ::testing::ExitedWithCode(0), "texture '.*grey.png': .*lut-is-device.ocio: its LUT .*zero.spi1d: is a device");
}

std::string errorOf(const MaterialDesc& d) {
  try {
    makeMaterial(d);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(Texture, MissingOrUnreadableFilesAreInputErrorsAtTheMaterialLine) {
  TempFolder dir;
  std::string missing = errorOf(texturedDesc(dir.path() / "wood.png"));
  EXPECT_EQ(missing.rfind("scene.json:7: material 'wood': texture '", 0), 0u) << missing;
  EXPECT_NE(missing.find("wood.png': file not found"), std::string::npos) << missing;
  std::string garbage = errorOf(texturedDesc(dir.write("bad.png", "not an image")));
  EXPECT_EQ(garbage.rfind("scene.json:7: material 'wood': texture '", 0), 0u) << garbage;
  EXPECT_NE(garbage.find("cannot read the image"), std::string::npos) << garbage;
}

}  // namespace
}  // namespace phosphor
