// Photometric units: the scale given to an emission table makes the
// luminous quantity the user asked for come out exactly (K_m = 683.002 lm/W
// against V(λ)), and impossible requests are errors naming the scene line.

#include <gtest/gtest.h>

#include "core/render/lights.h"
#include "core/render/scene.h"
#include "spectral/colorimetry.h"
#include "spectral/data_directory.h"
#include "spectral/input_error.h"
#include "spectral/spectrum_catalog.h"
#include "spectral/spectrum_integral.h"

namespace phosphor {
namespace {

struct Photometry : ::testing::Test {
  SpectrumCatalog catalog = SpectrumCatalog::load(dataDirectory());
  SpectrumTable v = catalog.loadSpectrum("V");
  SpectrumTable fl11 = catalog.loadSpectrum("FL11");
  SourceLocation where{"scene.json", 7};
  EmissionDesc emission(EmissionUnit unit, double amount) {
    EmissionDesc e;
    e.spectrum = fl11;
    e.unit = unit;
    e.amount = amount;
    return e;
  }
};

TEST_F(Photometry, LuminousFluxOfAnAreaLight) {
  AreaLight a;
  a.area = 0.25f;
  double geometry = powerFactor(a);  // π A
  double s = emissionScale(emission(EmissionUnit::kLuminousFlux, 1700.0), geometry, v, true, where);
  EXPECT_NEAR(kKm * geometry * integrateProduct(fl11.scaled(s), v), 1700.0, 1e-9 * 1700.0);
}

TEST_F(Photometry, LuminanceAndIntensity) {
  double s = emissionScale(emission(EmissionUnit::kLuminance, 1000.0), 1.0, v, true, where);
  EXPECT_NEAR(kKm * integrateProduct(fl11.scaled(s), v), 1000.0, 1e-9);
  s = emissionScale(emission(EmissionUnit::kLuminousIntensity, 250.0), 4.0, v, false, where);
  EXPECT_NEAR(kKm * integrateProduct(fl11.scaled(s), v), 250.0, 1e-9);
  EXPECT_DOUBLE_EQ(emissionScale(emission(EmissionUnit::kRadiometric, 3.5), 1.0, v, true, where), 3.5);
}

TEST_F(Photometry, ImpossibleRequestsNameTheSceneLine) {
  auto expectError = [&](const EmissionDesc& e, bool area, const std::string& fragment) {
    try {
      emissionScale(e, 1.0, v, area, where);
      FAIL() << fragment;
    } catch (const InputError& err) {
      std::string what = err.what();
      EXPECT_EQ(what.rfind("scene.json:7: ", 0), 0u) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  };
  expectError(emission(EmissionUnit::kLuminance, 10.0), false, "area lights only");
  expectError(emission(EmissionUnit::kLuminousIntensity, 10.0), true, "point and spot");
  expectError(emission(EmissionUnit::kLuminousFlux, 0.0), true, "finite and positive");
  expectError(emission(EmissionUnit::kLuminousFlux, -5.0), true, "finite and positive");
  EmissionDesc infrared = emission(EmissionUnit::kLuminousFlux, 100.0);
  infrared.spectrum = SpectrumTable({900, 1000}, {1, 1}, "infrared");
  expectError(infrared, true, "no visible content");
  EmissionDesc dark = emission(EmissionUnit::kRadiometric, 1.0);
  dark.spectrum = SpectrumTable({400, 700}, {0, 0}, "dark");
  expectError(dark, true, "zero everywhere");
}

}  // namespace
}  // namespace phosphor
