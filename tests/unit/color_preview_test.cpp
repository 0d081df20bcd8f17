// Previews through OpenColorIO: D65 white and grey land where the sRGB
// standard puts them (IEC 61966-2-1: 0.18 linear encodes to 0.4614), the
// ACES view keeps neutrals neutral, automatic exposure maps the log-average
// luminance to 0.18, the PNG holds the values, and bad names are errors
// that list the valid ones.

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>

#include "core/output/color_preview.h"

namespace phosphor {
namespace {

// A one-pixel-per-value film of D65-white XYZ with the given luminances.
Film greyFilm(const std::vector<double>& luminance) {
  Film f(int(luminance.size()), 1, {"X", "Y", "Z"});
  for (std::size_t i = 0; i < luminance.size(); ++i) {
    double v[3] = {0.95047 * luminance[i], luminance[i], 1.08883 * luminance[i]};
    f.add(int(i), 0, v);
  }
  return f;
}

double srgbEncode(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055; }

TEST(ColorPreview, UntonemappedSrgbOfD65WhiteAndGrey) {
  PreviewOptions o;
  o.view = "Un-tone-mapped";
  o.stops = 0.0;
  std::vector<float> px = previewPixels(greyFilm({1.0, 0.18}), o);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(px[c], 1.0f, 2e-3f);
    EXPECT_NEAR(px[3 + c], srgbEncode(0.18), 2e-3f);
  }
}

TEST(ColorPreview, AcesViewKeepsNeutralsNeutralAndOrdered) {
  PreviewOptions o;
  o.stops = 0.0;
  std::vector<float> px = previewPixels(greyFilm({0.02, 0.18, 1.0, 8.0}), o);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(px[3 * i], px[3 * i + 1], 3e-3f) << i;
    EXPECT_NEAR(px[3 * i + 2], px[3 * i + 1], 3e-3f) << i;
    if (i > 0) {
      EXPECT_GT(px[3 * i + 1], px[3 * (i - 1) + 1]) << i;
    }
  }
}

TEST(ColorPreview, AutomaticExposureMapsTheLogAverageTo018) {
  PreviewOptions o;
  o.view = "Un-tone-mapped";
  std::vector<float> px = previewPixels(greyFilm({500.0, 500.0}), o);  // cd/m²
  EXPECT_NEAR(px[1], srgbEncode(0.18), 2e-3f);
}

TEST(ColorPreview, WritesAPngWithThoseValues) {
  std::filesystem::path path = std::filesystem::temp_directory_path() / "phosphor_preview_test.png";
  PreviewOptions o;
  o.view = "Un-tone-mapped";
  o.stops = 0.0;
  writePreviewPng(path, greyFilm({1.0, 0.18}), o);
  auto in = OIIO::ImageInput::open(path.string());
  ASSERT_TRUE(in);
  unsigned char px[6];
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px));
  in->close();
  EXPECT_NEAR(px[0], 255, 1);
  EXPECT_NEAR(px[4], std::lround(255 * srgbEncode(0.18)), 1);
  std::filesystem::remove(path);
}

TEST(ColorPreview, BadNamesAreErrorsListingTheValidOnes) {
  auto expectError = [](PreviewOptions o, const std::string& fragment) {
    try {
      validatePreviewOptions(o);
      FAIL() << fragment;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  PreviewOptions o;
  o.display = "Rec.2100";
  expectError(o, "(displays: sRGB)");
  o = PreviewOptions{};
  o.view = "Filmic";
  expectError(o, "(views: ACES 1.0 - SDR Video, Un-tone-mapped)");
  o = PreviewOptions{};
  o.config = "/nonexistent/config.ocio";
  expectError(o, "no such OpenColorIO config");
  Film notXyz(1, 1, {"melanopic"});
  EXPECT_THROW(previewPixels(notXyz, PreviewOptions{}), std::runtime_error);
}

}  // namespace
}  // namespace phosphor

namespace phosphor {
namespace {

// More exposure never darkens a pixel (issue 15: beyond about +20 stops the
// ACES view turned bright pixels black): from -10 to +120 stops, for grey
// and saturated colours, every channel is non-decreasing and ends at white.
TEST(ColorPreview, MoreExposureNeverDarkensAndSaturatesToWhite) {
  Film f(3, 1, {"X", "Y", "Z"});
  const double xyz[3][3] = {{0.95047, 1.0, 1.08883}, {0.41, 0.21, 0.02}, {0.18, 0.07, 0.95}};
  for (int i = 0; i < 3; ++i) f.add(i, 0, xyz[i]);
  for (const char* view : {"ACES 1.0 - SDR Video", "Un-tone-mapped"}) {
    PreviewOptions o;
    o.view = view;
    std::vector<float> last(9, 0.0f);
    for (int stops = -10; stops <= 120; stops += 2) {
      o.stops = stops;
      std::vector<float> px = previewPixels(f, o);
      for (int k = 0; k < 9; ++k) EXPECT_GE(px[k], last[k] - 2e-3f) << view << ", " << stops << " stops, value " << k;
      last = px;
    }
    EXPECT_GT(last[0], 0.99f) << view;  // grey ends white
  }
}

}  // namespace
}  // namespace phosphor
