// Photometric units: the scale given to an emission table makes the
// luminous quantity the user asked for come out exactly (K_m = 683.002 lm/W
// against V(λ)). Impossible requests are the parser's errors, tested with
// the rest of the scene errors (scene_error_test.cpp, "emission").

#include <gtest/gtest.h>

#include "core/render/lights.h"
#include "core/render/scene.h"
#include "spectral/colorimetry.h"
#include "spectral/data_directory.h"
#include "spectral/spectrum_catalog.h"
#include "spectral/spectrum_integral.h"

namespace phosphor {
namespace {

struct Photometry : ::testing::Test {
  SpectrumCatalog catalog = SpectrumCatalog::load(dataDirectory());
  SpectrumTable v = catalog.loadSpectrum("V");
  SpectrumTable fl11 = catalog.loadSpectrum("FL11");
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
  double s = emissionScale(emission(EmissionUnit::kLuminousFlux, 1700.0), geometry, v);
  EXPECT_NEAR(kKm * geometry * integrateProduct(fl11.scaled(s), v), 1700.0, 1e-9 * 1700.0);
}

TEST_F(Photometry, LuminanceAndIntensity) {
  double s = emissionScale(emission(EmissionUnit::kLuminance, 1000.0), 1.0, v);
  EXPECT_NEAR(kKm * integrateProduct(fl11.scaled(s), v), 1000.0, 1e-9);
  s = emissionScale(emission(EmissionUnit::kLuminousIntensity, 250.0), 4.0, v);
  EXPECT_NEAR(kKm * integrateProduct(fl11.scaled(s), v), 250.0, 1e-9);
  EXPECT_DOUBLE_EQ(emissionScale(emission(EmissionUnit::kRadiometric, 3.5), 1.0, v), 3.5);
}

}  // namespace
}  // namespace phosphor
