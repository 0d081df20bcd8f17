// RGB upsampling (Jakob & Hanika 2019): the Rec.709 matrix derived from the
// chromaticities against the published one, and for many colours the round
// trip reflectance → XYZ under D65 (colorimetry.h, an independent path) →
// linear Rec.709, which must give the target back, with the spectrum in [0, 1].

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "spectral/colorimetry.h"
#include "spectral/data_directory.h"
#include "spectral/rgb_upsampling.h"
#include "spectral/spectrum_catalog.h"

namespace phosphor {
namespace {

const SpectrumCatalog& catalog() {
  static const SpectrumCatalog c = SpectrumCatalog::load(dataDirectory());
  return c;
}

const RgbUpsampler& upsampler() {
  static const RgbUpsampler u(catalog().loadSpectrum("D65"), catalog().loadSensor("CIE1931-2"));
  return u;
}

Vector3d roundTrip(const SpectrumTable& reflectance) {
  Tristimulus xyz = reflectanceXyz(reflectance, catalog().loadSpectrum("D65"),
                                   catalog().loadSensor("CIE1931-2"));
  return multiply(upsampler().xyzToRgb(), Vector3d{xyz.X / 100, xyz.Y / 100, xyz.Z / 100});
}

TEST(RgbUpsampling, MatrixFromChromaticitiesMatchesThePublishedSrgbMatrix) {
  // IEC 61966-2-1 (sRGB), XYZ → linear RGB, for the D65 white (0.3127, 0.3290).
  const Matrix3d published{{{3.2406, -1.5372, -0.4986},
                            {-0.9689, 1.8758, 0.0415},
                            {0.0557, -0.2040, 1.0570}}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(upsampler().xyzToRgb()[r][c], published[r][c], 1e-3);
  EXPECT_NEAR(upsampler().white().x, 0.3127, 2e-4);
  EXPECT_NEAR(upsampler().white().y, 0.3290, 2e-4);
}

TEST(RgbUpsampling, RoundTripMatchesTheTargetAndStaysInTheUnitInterval) {
  std::vector<Vector3d> colours = {
      {0.18, 0.18, 0.18}, {0.5, 0.5, 0.5},   {0.8, 0.1, 0.1},    {0.1, 0.8, 0.1},
      {0.1, 0.1, 0.8},    {0.9, 0.05, 0.05}, {0.05, 0.9, 0.05},  {0.05, 0.05, 0.9},
      {1.0, 0.0, 0.0},    {0.0, 1.0, 0.0},   {0.0, 0.0, 1.0},    {1.0, 1.0, 0.0},
      {0.0, 1.0, 1.0},    {1.0, 0.0, 1.0},   {0.8, 0.6, 0.2},    {0.2, 0.4, 0.7},
      {0.95, 0.95, 0.9},  {0.02, 0.01, 0.03}, {0.725, 0.71, 0.68}, {0.63, 0.065, 0.05},
      {0.14, 0.45, 0.091}, {0.5, 0.5, 0.0},  {0.01, 0.0, 0.0},   {1.0, 1.0, 0.99}};
  std::mt19937 rng(20190501);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 40; ++i) colours.push_back({u(rng), u(rng), u(rng)});
  for (const Vector3d& rgb : colours) {
    SCOPED_TRACE(testing::Message() << rgb[0] << ", " << rgb[1] << ", " << rgb[2]);
    std::optional<RgbFit> fit = upsampler().fitReflectance(rgb);
    ASSERT_TRUE(fit.has_value());
    Vector3d back = roundTrip(fit->reflectance);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(back[c], rgb[c], 1e-3);
    EXPECT_LT(fit->residual, 1e-8);
    EXPECT_GE(fit->reflectance.minValue(), 0.0);
    EXPECT_LE(fit->reflectance.maxValue(), 1.0);
    EXPECT_EQ(fit->reflectance.size(), 471u);
    EXPECT_DOUBLE_EQ(fit->reflectance.minLambda(), 360.0);
    EXPECT_DOUBLE_EQ(fit->reflectance.maxLambda(), 830.0);
    // The coefficients reported in λ (nm) describe the tabulated sigmoid.
    for (double lambda : {360.0, 455.0, 550.0, 701.0, 830.0})
      EXPECT_NEAR(fit->polynomial.eval(lambda), fit->reflectance.eval(lambda), 1e-9);
  }
}

TEST(RgbUpsampling, WhiteAndBlackAreTheConstantLimitsAndGreysAreFlat) {
  std::optional<RgbFit> white = upsampler().fitReflectance({1.0, 1.0, 1.0});
  std::optional<RgbFit> black = upsampler().fitReflectance({0.0, 0.0, 0.0});
  ASSERT_TRUE(white && black);
  EXPECT_EQ(white->reflectance.size(), 2u);
  EXPECT_DOUBLE_EQ(white->reflectance.minValue(), 1.0);
  EXPECT_DOUBLE_EQ(white->reflectance.maxValue(), 1.0);
  EXPECT_DOUBLE_EQ(black->reflectance.maxValue(), 0.0);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(roundTrip(white->reflectance)[c], 1.0, 1e-9);
    EXPECT_NEAR(roundTrip(black->reflectance)[c], 0.0, 1e-12);
  }
  std::optional<RgbFit> grey = upsampler().fitReflectance({0.18, 0.18, 0.18});
  ASSERT_TRUE(grey);
  EXPECT_NEAR(grey->reflectance.minValue(), 0.18, 1e-9);
  EXPECT_NEAR(grey->reflectance.maxValue(), 0.18, 1e-9);
}

TEST(RgbUpsampling, ComponentsOutsideTheUnitIntervalAreRejected) {
  EXPECT_THROW(upsampler().fitReflectance({1.2, 0.5, 0.5}), std::invalid_argument);
  EXPECT_THROW(upsampler().fitReflectance({0.5, -0.1, 0.5}), std::invalid_argument);
  EXPECT_THROW(upsampler().fitReflectance({0.5, NAN, 0.5}), std::invalid_argument);
}

}  // namespace
}  // namespace phosphor
