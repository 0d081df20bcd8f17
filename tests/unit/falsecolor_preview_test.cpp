// False-colour luminance previews: luminances land on the log scale where
// log10 puts them (checked against OpenImageIO's map at the expected
// position), out-of-range values clamp, non-finite pixels are black, the
// camera's exposure is undone, the automatic range brackets the image in
// decades, the legend is drawn with its labels, and bad options are errors.

#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>

#include "core/output/falsecolor_preview.h"

namespace phosphor {
namespace {

Film luminanceFilm(const std::vector<double>& luminance) {
  Film f(int(luminance.size()), 1, {"X", "Y", "Z"});
  for (std::size_t i = 0; i < luminance.size(); ++i) {
    double v[3] = {0.95047 * luminance[i], luminance[i], 1.08883 * luminance[i]};
    f.add(int(i), 0, v);
  }
  return f;
}

// The sRGB encoding of a linear value, IEC 61966-2-1's closed form.
float srgbEncoded(float linear) {
  return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

// The map's colour at position t: OpenImageIO's (linear) value, sRGB-encoded.
std::array<float, 3> mapColour(float t, const std::string& map = "turbo") {
  OIIO::ImageBuf one(OIIO::ImageSpec(1, 1, 1, OIIO::TypeDesc::FLOAT));
  one.setpixel(0, 0, &t);
  OIIO::ImageBuf rgb = OIIO::ImageBufAlgo::color_map(one, 0, map);
  std::array<float, 3> c{};
  rgb.getpixel(0, 0, c.data());
  for (float& v : c) v = srgbEncoded(v);
  return c;
}

void expectColour(const FalseColorImage& img, int x, int y, const std::array<float, 3>& c, const char* what) {
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(img.rgb[(std::size_t(y) * img.width + x) * 3 + k], c[k], 1e-5f) << what << ", channel " << k;
}

TEST(FalseColor, LuminanceSitsOnTheLogScale) {
  FalseColorOptions o;
  o.minLuminance = 1.0;
  o.maxLuminance = 1000.0;
  o.legend = false;
  FalseColorImage img = falseColorImage(luminanceFilm({1.0, 10.0, 100.0, 1000.0, std::sqrt(10.0), 0.01, 5e4, 0.0}), o);
  ASSERT_EQ(img.width, 8);
  ASSERT_EQ(img.height, 1);
  expectColour(img, 0, 0, mapColour(0.0f), "1 cd/m2 (bottom)");
  expectColour(img, 1, 0, mapColour(1.0f / 3.0f), "10 cd/m2");
  expectColour(img, 2, 0, mapColour(2.0f / 3.0f), "100 cd/m2");
  expectColour(img, 3, 0, mapColour(1.0f), "1000 cd/m2 (top)");
  expectColour(img, 4, 0, mapColour(1.0f / 6.0f), "half a decade");
  expectColour(img, 5, 0, mapColour(0.0f), "below the range");
  expectColour(img, 6, 0, mapColour(1.0f), "above the range");
  expectColour(img, 7, 0, mapColour(0.0f), "no light");
}

// The colours the maps are published with (sRGB; matplotlib 3.6.3's
// tables, Turbo by Mikhailov 2019, viridis and inferno by van der Walt and
// Smith 2015) at the bottom, middle and top of the scale. Round 1 wrote
// OpenImageIO's linear values as they were: the middle of turbo came out
// (95, 249, 11) instead of (164, 252, 60), and viridis was no longer
// perceptually uniform. OpenImageIO's maps interpolate fewer knots than
// the 256-entry tables, hence the tolerance of 0.01.
TEST(FalseColor, ColoursAreThePublishedMapsInSrgb) {
  struct Published {
    const char* map;
    std::array<std::array<float, 3>, 3> rgb;  // at 1, 10 and 100 cd/m²: t = 0, 0.5, 1
  };
  const Published published[] = {
      {"turbo", {{{0.18995f, 0.07176f, 0.23217f}, {0.64362f, 0.98999f, 0.23356f}, {0.47960f, 0.01583f, 0.01055f}}}},
      {"viridis", {{{0.26700f, 0.00487f, 0.32942f}, {0.12757f, 0.56695f, 0.55056f}, {0.99325f, 0.90616f, 0.14394f}}}},
      {"inferno", {{{0.00146f, 0.00047f, 0.01387f}, {0.73568f, 0.21591f, 0.33025f}, {0.98836f, 0.99836f, 0.64492f}}}},
  };
  for (const Published& p : published) {
    FalseColorOptions o;
    o.map = p.map;
    o.minLuminance = 1.0;
    o.maxLuminance = 100.0;
    o.legend = false;
    FalseColorImage img = falseColorImage(luminanceFilm({1.0, 10.0, 100.0}), o);
    for (int x = 0; x < 3; ++x)
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(img.rgb[std::size_t(x) * 3 + k], p.rgb[std::size_t(x)][std::size_t(k)], 0.01f)
            << p.map << " at t = " << x * 0.5 << ", channel " << k;
  }
}

TEST(FalseColor, NonFinitePixelsAreBlack) {
  FalseColorOptions o;
  o.minLuminance = 1.0;
  o.maxLuminance = 100.0;
  o.legend = false;
  FalseColorImage img = falseColorImage(luminanceFilm({NAN, INFINITY, 10.0}), o);
  expectColour(img, 0, 0, {0, 0, 0}, "NaN");
  expectColour(img, 1, 0, {0, 0, 0}, "Inf");
  expectColour(img, 2, 0, mapColour(0.5f), "10 cd/m2");
}

TEST(FalseColor, UndoesTheCameraExposure) {
  FalseColorOptions o;
  o.minLuminance = 1.0;
  o.maxLuminance = 100.0;
  o.legend = false;
  o.luminanceScale = 0.25;  // a camera exposure of 4
  FalseColorImage img = falseColorImage(luminanceFilm({40.0}), o);
  expectColour(img, 0, 0, mapColour(0.5f), "40 · 0.25 = 10 cd/m2");
}

TEST(FalseColor, AutomaticRangeBracketsTheImageInDecades) {
  FalseColorOptions o;
  std::vector<double> values;
  for (int i = 0; i < 1000; ++i) values.push_back(3.0 * std::pow(4000.0 / 3.0, i / 999.0));
  LuminanceRange r = falseColorRange(luminanceFilm(values), o);
  EXPECT_DOUBLE_EQ(r.lo, 1.0);
  EXPECT_DOUBLE_EQ(r.hi, 1e4);

  // Ten decades of content: six are shown, the brightest.
  values.clear();
  for (int i = 0; i < 1000; ++i) values.push_back(std::pow(10.0, -4.5 + 10.0 * i / 999.0));
  r = falseColorRange(luminanceFilm(values), o);
  EXPECT_NEAR(r.hi, 1e6, 1e-6);
  EXPECT_NEAR(r.lo, 1.0, 1e-12);

  // A flat image still spans a decade; a black one gets a nominal range.
  r = falseColorRange(luminanceFilm(std::vector<double>(16, 100.0)), o);
  EXPECT_NEAR(r.lo, 10.0, 1e-12);
  EXPECT_NEAR(r.hi, 100.0, 1e-12);
  r = falseColorRange(luminanceFilm(std::vector<double>(16, 0.0)), o);
  EXPECT_LT(r.lo, r.hi);

  // One bound given: the other stays a decade away when it would cross.
  o.maxLuminance = 0.5;
  r = falseColorRange(luminanceFilm(std::vector<double>(16, 100.0)), o);
  EXPECT_DOUBLE_EQ(r.hi, 0.5);
  EXPECT_DOUBLE_EQ(r.lo, 0.05);
}

TEST(FalseColor, LegendShowsTheBarAndItsLabels) {
  FalseColorOptions o;
  o.minLuminance = 0.1;
  o.maxLuminance = 1000.0;
  FalseColorImage img = falseColorImage(luminanceFilm(std::vector<double>(64, 5.0)), o);
  EXPECT_TRUE(img.warning.empty()) << img.warning;
  EXPECT_EQ(img.legendX, 64);
  EXPECT_GT(img.width, 64 + 60);
  EXPECT_EQ(img.height, 200);  // a one-row film gets a legend tall enough to read

  // Walking down the legend strip, the brightest colour of the map comes
  // before the darkest: the bar runs from the top of the range down.
  auto distance = [&](int x, int y, const std::array<float, 3>& c) {
    double d = 0;
    for (int k = 0; k < 3; ++k) d += std::abs(img.rgb[(std::size_t(y) * img.width + x) * 3 + k] - c[k]);
    return d;
  };
  int topRow = -1, bottomRow = -1;
  for (int y = 0; y < img.height; ++y)
    for (int x = img.legendX; x < img.width; ++x) {
      if (topRow < 0 && distance(x, y, mapColour(1.0f)) < 0.02) topRow = y;
      if (distance(x, y, mapColour(0.0f)) < 0.02) bottomRow = y;
    }
  ASSERT_GE(topRow, 0);
  EXPECT_GT(bottomRow, topRow + img.height / 2);

  // Labels are white text on dark grey: five labels and the title put
  // hundreds of light, neutral pixels in the strip (none without a font).
  int light = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = img.legendX; x < img.width; ++x)
      if (distance(x, y, {1, 1, 1}) < 1.2 && distance(x, y, mapColour(1.0f)) > 0.5) ++light;
  EXPECT_GT(light, 200);
}

TEST(FalseColor, LabelsReadAsNumbersInOneFormat) {
  using Labels = std::vector<std::string>;
  EXPECT_EQ(legendLabels({0.01, 1.0, 250.0, 1e4, 1e5}), (Labels{"0.01", "1", "250", "10000", "100000"}));
  EXPECT_EQ(legendLabels({1e-4, 1e-3}), (Labels{"0.0001", "0.001"}));
  // One label beyond plain decimals puts the whole legend in powers of ten
  // (round 1 mixed "10000" with "1e+05" on one bar).
  EXPECT_EQ(legendLabels({1e3, 1e4, 1e5, 1e6}), (Labels{"1e+03", "1e+04", "1e+05", "1e+06"}));
  EXPECT_EQ(legendLabels({1e-6, 2.5e-5}), (Labels{"1e-06", "2.5e-05"}));
}

TEST(FalseColor, WritesThePng) {
  std::filesystem::path path = std::filesystem::temp_directory_path() / "phosphor_falsecolor_test.png";
  FalseColorOptions o;
  o.legend = false;
  o.minLuminance = 1.0;
  o.maxLuminance = 100.0;
  writeFalseColorPng(path, luminanceFilm({1.0, 10.0, 100.0}), o);
  auto in = OIIO::ImageInput::open(path.string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().width, 3);
  std::vector<unsigned char> px(9);
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
  std::array<float, 3> mid = mapColour(0.5f);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(px[3 + k], mid[k] * 255.0f, 1.0f);
  in->close();
  std::filesystem::remove(path);
}

TEST(FalseColor, BadOptionsAreClearErrors) {
  FalseColorOptions o;
  o.map = "jet";
  try {
    validateFalseColorOptions(o);
    FAIL() << "an unknown map was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown false colour map 'jet' (maps: turbo, viridis"), std::string::npos) << e.what();
  }
  o.map = "viridis";
  o.minLuminance = 10.0;
  o.maxLuminance = 1.0;
  EXPECT_THROW(validateFalseColorOptions(o), std::runtime_error);
  o.minLuminance = -1.0;
  EXPECT_THROW(validateFalseColorOptions(o), std::runtime_error);
  Film spectral(2, 2, {"S0.550,000000nm"});
  EXPECT_THROW(falseColorImage(spectral, FalseColorOptions{}), std::runtime_error);
}

}  // namespace
}  // namespace phosphor
