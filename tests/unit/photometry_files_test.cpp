// The example luminaire files of data/photometry/ against answers from
// outside Phosphor: the closed form they were written from
// (tools/make_photometry_examples.py) and the flux and symmetry expansion
// of an independent EULUMDAT reader (eulumdat-py and eulumdat-analysis,
// tools/photometry_flux_fixture.py -> independent-flux.json).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

#include "spectral/photometry/photometric_file.h"

namespace phosphor {
namespace {

const std::string kDir = std::string(PHOSPHOR_SOURCE_DATA_DIR) + "/photometry/";

TEST(PhotometryFiles, TheDownlightMatchesAnIndependentReaderAndItsClosedForm) {
  std::ifstream in(kDir + "independent-flux.json");
  ASSERT_TRUE(in) << kDir;
  nlohmann::json fixture = nlohmann::json::parse(in);
  const nlohmann::json& entry = fixture["files"]["downlight.ldt"];
  PhotometricFile ldt = readPhotometricFile(kDir + "downlight.ldt");
  double flux = ldt.table.luminousFlux();
  // Both are second-order quadratures of the same 2.5-degree samples (the
  // exact integral of our bilinear interpolant; the CIE 190 zonal
  // trapezoid). They differ by 4.8e-4 and the closed form lies between
  // them; 1e-3 relative is twice that, far below any reading error (a
  // wrong lamp flux, factor or mirror is a few per cent or more).
  EXPECT_NEAR(flux / entry["flux_lm"].get<double>(), 1.0, 1e-3);
  EXPECT_NEAR(flux / entry["closed_form_lm"].get<double>(), 1.0, 1e-3);
  ASSERT_TRUE(ldt.ratedLumens.has_value());
  EXPECT_DOUBLE_EQ(*ldt.ratedLumens, entry["lamp_flux_lm"].get<double>());
  // The independent symmetry expansion, at the file's own angles (the
  // file holds 4 decimals of cd/klm: 2000/1000 * 5e-5 cd).
  for (const nlohmann::json& s : entry["candela_samples"])
    EXPECT_NEAR(ldt.table.intensityAt(s[0].get<double>(), s[1].get<double>()), s[2].get<double>(), 1e-4)
        << "C " << s[0] << ", gamma " << s[1];
}

TEST(PhotometryFiles, TheIesAndEulumdatDownlightsAreTheSameLuminaire) {
  PhotometricFile ies = readPhotometricFile(kDir + "downlight.ies");
  PhotometricFile ldt = readPhotometricFile(kDir + "downlight.ldt");
  EXPECT_EQ(ies.format, "IES LM-63-2002");
  EXPECT_EQ(ldt.format, "EULUMDAT");
  EXPECT_NEAR(ies.table.luminousFlux(), ldt.table.luminousFlux(), 1e-6 * ldt.table.luminousFlux());
  for (double c : {0.0, 40.0, 100.0, 200.0, 333.0})
    for (double g : {0.0, 10.0, 47.0, 89.0, 95.0, 170.0})
      EXPECT_NEAR(ies.table.intensityAt(c, g), ldt.table.intensityAt(c, g), 2e-4) << c << " " << g;
  EXPECT_NEAR(ies.openingWidthM, ldt.openingWidthM, 1e-12);
}

}  // namespace
}  // namespace phosphor
