// The texture basis (spectral/srgb_basis.h, data/spectra/srgb_basis.csv):
// each column lit by D65 and seen by the CIE 1931 observer, XYZ → linear
// Rec.709 by the matrix of rgb_color_space.h (an independent path: the exact
// integrals of colorimetry.h), is its primary; white is 1; every reflectance
// of a colour in the unit cube stays in [0, 1].

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "spectral/colorimetry.h"
#include "spectral/data_directory.h"
#include "spectral/rgb_upsampling.h"
#include "spectral/spectrum_catalog.h"
#include "spectral/srgb_basis.h"

namespace phosphor {
namespace {

const SpectrumCatalog& catalog() {
  static const SpectrumCatalog c = SpectrumCatalog::load(dataDirectory());
  return c;
}

const SrgbBasis& basis() {
  static const SrgbBasis b = SrgbBasis::load(catalog());
  return b;
}

Vector3d rgbOf(const SpectrumTable& reflectance) {
  SpectrumTable d65 = catalog().loadSpectrum("D65");
  Sensor cie = catalog().loadSensor("CIE1931-2");
  Matrix3d toRgb = xyzToRgbMatrix(kRec709Primaries, chromaticity(relativeXyz(d65, cie)));
  Tristimulus xyz = reflectanceXyz(reflectance, d65, cie);
  return multiply(toRgb, Vector3d{xyz.X / 100, xyz.Y / 100, xyz.Z / 100});
}

TEST(SrgbBasis, EachColumnIsItsRec709PrimaryUnderD65) {
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE(k);
    Vector3d rgb = rgbOf(basis().column(k));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgb[c], c == k ? 1.0 : 0.0, 1e-12);
  }
}

TEST(SrgbBasis, WhiteIsOneAndAnyUnitCubeColourStaysInTheUnitInterval) {
  std::mt19937 rng(2019);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double lambda = 360.0; lambda <= 830.0; lambda += 0.25) {
    Vector3d b = basis().eval(lambda);
    EXPECT_NEAR(b[0] + b[1] + b[2], 1.0, 1e-12) << lambda;
    EXPECT_NEAR(basis().reflectance({1.0, 1.0, 1.0}, lambda), 1.0, 1e-12) << lambda;
    EXPECT_EQ(basis().reflectance({0.0, 0.0, 0.0}, lambda), 0.0);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(b[k], 0.0);
      EXPECT_LE(b[k], 1.0);
      // One lookup for three columns is the same as the columns' own tables.
      EXPECT_NEAR(b[k], basis().column(k).eval(lambda), 1e-15);
    }
    Vector3d rgb{u(rng), u(rng), u(rng)};
    double rho = basis().reflectance(rgb, lambda);
    EXPECT_GE(rho, 0.0);
    EXPECT_LE(rho, 1.0);
  }
}

TEST(SrgbBasis, AGreyIsFlatAndAColourRoundTrips) {
  // Linear: the reflectance of (r, g, b) has colour (r, g, b) exactly.
  Vector3d target{0.2158605, 0.5, 0.8};
  std::vector<double> lambda, value;
  for (double l = 360.0; l <= 830.0; l += 5.0) {
    lambda.push_back(l);
    value.push_back(basis().reflectance(target, l));
    EXPECT_NEAR(basis().reflectance({0.3, 0.3, 0.3}, l), 0.3, 1e-12);
  }
  Vector3d rgb = rgbOf(SpectrumTable(lambda, value, "mix"));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgb[c], target[c], 1e-6);
}

TEST(SrgbBasis, RejectsABasisThatDoesNotSumToOne) {
  SpectrumFile f;
  f.columns = {"r", "g", "b"};
  for (double v : {0.5, 0.3, 0.3}) f.tables.emplace_back(std::vector<double>{400, 700},
                                                         std::vector<double>{v, v}, "c");
  EXPECT_THROW(SrgbBasis{f}, std::invalid_argument);
  f.tables.pop_back();
  EXPECT_THROW(SrgbBasis{f}, std::invalid_argument);
}

}  // namespace
}  // namespace phosphor
