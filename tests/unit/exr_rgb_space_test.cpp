// The EXR's RGB space as the file declares it, in Phosphor's config and in
// the OpenColorIO project's ACES CG and studio configs (data/ocio/aces):
//   - the header chromaticities are each space's own primaries and white,
//     against the values the standards publish (SMPTE ST 2065-1 for AP0,
//     Academy S-2014-004 for AP1, ITU-R BT.709 and BT.2020, SMPTE EG 432-1
//     for P3-D65), not Phosphor's table;
//   - RGB -> XYZ with those chromaticities (the normalised primary matrix),
//     then the Bradford adaptation of the space's white to D65, is the
//     conversion the XYZ layers hold (computed here from the published
//     Bradford cone matrix, in double);
//   - data and non-linear spaces are refused, by their encoding or, where a
//     config gives none, because their conversion is not a matrix.

#include <gtest/gtest.h>

#include <OpenColorIO/OpenColorIO.h>

#include <array>
#include <cmath>
#include <string>

#include "core/output/exr_rgb_space.h"
#include "core/output/ocio_roles.h"
#include "core/render/shared/ocio_files.h"
#include "spectral/data_directory.h"

namespace phosphor {
namespace {

namespace OCIO = OCIO_NAMESPACE;
using Mat = std::array<double, 9>;
using Chroma = std::array<double, 8>;

std::filesystem::path configFile(const std::string& which) {
  if (which == "phosphor") return dataDirectory() / "ocio" / "config.ocio";
  return dataDirectory() / "ocio" / "aces" / (which + "-config-v1.0.0_aces-v1.3_ocio-v2.1.ocio");
}

ExrRgbSpace describe(const std::string& which, const std::string& space) {
  std::filesystem::path path = configFile(which);
  OCIO::ConstConfigRcPtr config = loadOcioConfig(path);
  return describeExrRgbSpace(config, path, space, filmXyzSpace(config, path));
}

Mat times(const Mat& a, const Mat& b) {
  Mat m{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) m[3 * r + c] += a[3 * r + k] * b[3 * k + c];
  return m;
}

Mat inverse(const Mat& m) {
  double det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
               m[2] * (m[3] * m[7] - m[4] * m[6]);
  return {(m[4] * m[8] - m[5] * m[7]) / det, (m[2] * m[7] - m[1] * m[8]) / det, (m[1] * m[5] - m[2] * m[4]) / det,
          (m[5] * m[6] - m[3] * m[8]) / det, (m[0] * m[8] - m[2] * m[6]) / det, (m[2] * m[3] - m[0] * m[5]) / det,
          (m[3] * m[7] - m[4] * m[6]) / det, (m[1] * m[6] - m[0] * m[7]) / det, (m[0] * m[4] - m[1] * m[3]) / det};
}

std::array<double, 3> xyzOf(double x, double y) { return {x / y, 1.0, (1.0 - x - y) / y}; }

// The normalised primary matrix (SMPTE RP 177): RGB -> XYZ, white -> Y = 1.
Mat primaryMatrix(const Chroma& c) {
  Mat p{};
  for (int i = 0; i < 3; ++i) {
    auto v = xyzOf(c[2 * i], c[2 * i + 1]);
    for (int r = 0; r < 3; ++r) p[3 * r + i] = v[r];
  }
  auto w = xyzOf(c[6], c[7]);
  Mat inv = inverse(p);
  std::array<double, 3> s{};
  for (int r = 0; r < 3; ++r) s[r] = inv[3 * r] * w[0] + inv[3 * r + 1] * w[1] + inv[3 * r + 2] * w[2];
  for (int r = 0; r < 3; ++r)
    for (int c2 = 0; c2 < 3; ++c2) p[3 * r + c2] *= s[c2];
  return p;
}

// Bradford (Lam 1985, as in CIE 160 and the ACES configs' "_BFD"
// transforms): von Kries scaling in its cone space.
Mat bradford(double xw, double yw) {
  const Mat cone = {0.8951, 0.2664, -0.1614, -0.7502, 1.7135, 0.0367, 0.0389, -0.0685, 1.0296};
  auto from = xyzOf(xw, yw), to = xyzOf(0.3127, 0.3290);
  Mat d{};
  for (int r = 0; r < 3; ++r) {
    double a = cone[3 * r] * from[0] + cone[3 * r + 1] * from[1] + cone[3 * r + 2] * from[2];
    double b = cone[3 * r] * to[0] + cone[3 * r + 1] * to[1] + cone[3 * r + 2] * to[2];
    d[4 * r] = b / a;
  }
  return times(inverse(cone), times(d, cone));
}

void expectSpace(const std::string& which, const std::string& name, const Chroma& published, bool aces) {
  SCOPED_TRACE(which + " / " + name);
  ExrRgbSpace s = describe(which, name);
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(s.chromaticities[k], published[k], 1e-4) << "coordinate " << k;
  EXPECT_EQ(s.acesContainer, aces);
  // The XYZ layers are the header's RGB -> XYZ, adapted to D65.
  Mat expected = times(bradford(published[6], published[7]), primaryMatrix(published));
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(s.toXyzD65[k], expected[k], 2e-5) << "matrix element " << k;
}

constexpr Chroma kAp0 = {0.7347, 0.2653, 0.0, 1.0, 0.0001, -0.0770, 0.32168, 0.33767};
constexpr Chroma kAp1 = {0.713, 0.293, 0.165, 0.830, 0.128, 0.044, 0.32168, 0.33767};
constexpr Chroma kRec709 = {0.64, 0.33, 0.30, 0.60, 0.15, 0.06, 0.3127, 0.3290};
constexpr Chroma kRec2020 = {0.708, 0.292, 0.170, 0.797, 0.131, 0.046, 0.3127, 0.3290};
constexpr Chroma kP3D65 = {0.680, 0.320, 0.265, 0.690, 0.150, 0.060, 0.3127, 0.3290};

TEST(ExrRgbSpace, HeaderHoldsEachSpacesOwnPrimariesAndWhite) {
  for (const char* which : {"phosphor", "cg", "studio"}) {
    expectSpace(which, "ACEScg", kAp1, false);
    expectSpace(which, "ACES2065-1", kAp0, true);
    expectSpace(which, "Linear Rec.709 (sRGB)", kRec709, false);
  }
  for (const char* which : {"cg", "studio"}) {
    expectSpace(which, "Linear Rec.2020", kRec2020, false);
    expectSpace(which, "Linear P3-D65", kP3D65, false);
    expectSpace(which, "scene_linear", kAp1, false);  // a role
    expectSpace(which, "lin_srgb", kRec709, false);   // an alias
  }
}

void expectRefused(const std::string& which, const std::string& name, const std::string& why) {
  try {
    describe(which, name);
    ADD_FAILURE() << which << " / " << name << " was accepted";
  } catch (const std::runtime_error& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("colour space '" + name + "' " + why), std::string::npos) << what;
    EXPECT_NE(what.find("scene-linear spaces: ACES2065-1, ACEScg"), std::string::npos) << what;
    EXPECT_NE(what.find(configFile(which).string()), std::string::npos) << what;
  }
}

TEST(ExrRgbSpace, DataAndNonLinearSpacesAreRefused) {
  expectRefused("phosphor", "sRGB - Texture", "is not linear (encoding sdr-video)");
  expectRefused("phosphor", "Raw", "is data");
  expectRefused("studio", "Raw", "is data");
  expectRefused("studio", "ACEScct", "is not linear (encoding log)");
  expectRefused("studio", "ARRI LogC4", "is not linear (encoding log)");
  // The studio config gives 'sRGB - Texture' no encoding: its curve shows.
  expectRefused("studio", "sRGB - Texture", "is not linear (its conversion to XYZ is not a matrix)");
}

TEST(ExrRgbSpace, UnknownNameListsTheConfigsSpaces) {
  try {
    describe("phosphor", "Rec.2020");
    FAIL();
  } catch (const std::runtime_error& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("no colour space 'Rec.2020' (colour spaces: "), std::string::npos) << what;
    EXPECT_NE(what.find("ACEScg, CIE-XYZ-D65, Linear Rec.709 (sRGB)"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace phosphor
