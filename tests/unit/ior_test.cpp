// The IOR evaluator (core/render/materials/ior.h): closed forms for Cauchy and
// Sellmeier, tables, validation and the dispersive() flag.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/render/materials/ior.h"
#include "support/spectrum_fixtures.h"

namespace phosphor {
namespace {

std::string errorOf(const IorDesc& desc) {
  try {
    Ior ior(desc);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Ior, ConstantIsNotDispersive) {
  Ior ior(1.5);
  EXPECT_EQ(ior.eval(400), 1.5);
  EXPECT_EQ(ior.eval(800), 1.5);
  EXPECT_FALSE(ior.dispersive());
}

TEST(Ior, CauchyTakesWavelengthsInMicrometres) {
  Ior ior(CauchyIor{1.5, 0.01, 0.001});
  // λ = 0.5 µm: 1.5 + 0.01/0.25 + 0.001/0.0625.
  EXPECT_NEAR(ior.eval(500), 1.5 + 0.04 + 0.016, 1e-14);
  EXPECT_TRUE(ior.dispersive());
  EXPECT_FALSE(Ior(CauchyIor{1.4, 0.0, 0.0}).dispersive());
}

TEST(Ior, SellmeierMatchesBk7Catalogue) {
  Ior ior(test::bk7Sellmeier());
  // Schott N-BK7: n_d (587.56 nm) = 1.5168, n_F (486.13) = 1.5224, n_C (656.27) = 1.5143.
  EXPECT_NEAR(ior.eval(587.6), 1.5168, 1e-4);
  EXPECT_NEAR(ior.eval(486.13), 1.5224, 1e-4);
  EXPECT_NEAR(ior.eval(656.27), 1.5143, 1e-4);
  EXPECT_TRUE(ior.dispersive());
  EXPECT_GT(ior.eval(400), ior.eval(700));  // normal dispersion
}

TEST(Ior, TableIsInterpolatedAndFlatTablesAreNotDispersive) {
  Ior ior(SpectrumTable({350, 600, 850}, {1.6, 1.5, 1.45}, "glass"));
  EXPECT_DOUBLE_EQ(ior.eval(475), 1.55);
  EXPECT_TRUE(ior.dispersive());
  EXPECT_FALSE(Ior(test::flatSpectrum(1.33)).dispersive());
}

TEST(Ior, ClampsWavelengthsToTheValidatedRange) {
  Ior ior(CauchyIor{1.5, 0.01, 0.0});
  EXPECT_EQ(ior.eval(300), ior.eval(360));
  EXPECT_EQ(ior.eval(900), ior.eval(830));
  EXPECT_EQ(ior.eval(std::nan("")), ior.eval(360));
}

TEST(Ior, RejectsValuesBelowOneOrNotFinite) {
  EXPECT_NE(errorOf(0.9).find("n must be finite and ≥ 1 over 360–830 nm"), std::string::npos)
      << errorOf(0.9);
  EXPECT_FALSE(errorOf(std::nan("")).empty());
  EXPECT_FALSE(errorOf(INFINITY).empty());
  EXPECT_TRUE(errorOf(1.0).empty());  // index-matched is allowed
  EXPECT_FALSE(errorOf(CauchyIor{1.5, NAN, 0}).empty());
  // Above 1 at both ends of the range but 0.95 at the vertex, λ = 447.2 nm.
  EXPECT_NE(errorOf(CauchyIor{1.95, -0.4, 0.04}).find("447"), std::string::npos)
      << errorOf(CauchyIor{1.95, -0.4, 0.04});
  EXPECT_FALSE(errorOf(SpectrumTable({350, 500, 850}, {1.5, 0.99, 1.5}, "dip")).empty());
}

TEST(Ior, RejectsTablesThatDoNotCoverTheRange) {
  std::string e = errorOf(SpectrumTable({400, 700}, {1.5, 1.5}, "short"));
  EXPECT_NE(e.find("must cover 360–830 nm"), std::string::npos) << e;
}

TEST(Ior, RejectsSellmeierPolesInsideTheRange) {
  SellmeierIor s = test::bk7Sellmeier();
  s.c[1] = 0.25;  // a pole at 500 nm
  std::string e = errorOf(s);
  EXPECT_NE(e.find("pole C2"), std::string::npos) << e;
  EXPECT_NE(e.find("500 nm"), std::string::npos) << e;
  SellmeierIor below = {{1.0, 0.0, 0.0}, {0.01, 0.0, 0.0}};  // pole at 100 nm: fine
  EXPECT_TRUE(errorOf(below).empty()) << errorOf(below);
  EXPECT_FALSE(Ior(SellmeierIor{}).dispersive());  // every B_i = 0: n = 1
}

}  // namespace
}  // namespace phosphor
