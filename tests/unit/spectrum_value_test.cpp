// Every form a SPECTRUM value can take in a scene file, resolved to the
// table it stands for.

#include <gtest/gtest.h>

#include "core/scene/params/param_set.h"
#include "core/scene/spectrum_value.h"
#include "spectral/blackbody.h"
#include "spectral/colorimetry.h"
#include "spectral/data_directory.h"
#include "spectral/spectrum_integral.h"
#include "support/temp_folder.h"

namespace phosphor {
namespace {

const SpectrumCatalog& catalog() {
  static const SpectrumCatalog c = SpectrumCatalog::load(dataDirectory());
  return c;
}

class SpectrumValue : public ::testing::Test {
 protected:
  SpectrumTable resolve(const std::string& json, SpectrumRole role = SpectrumRole::kEmission) {
    ParamDocument doc = ParamDocument::parse("{\"s\": " + json + "}", "test.json");
    ParamSet root = doc.rootObject();
    SpectrumTable t = resolver_.resolve(root.require("s"), role);
    root.finish();
    return t;
  }

  testing_support::TempFolder dir_;
  SpectrumResolver resolver_{catalog(), dir_.path()};
};

void expectSameTable(const SpectrumTable& a, const SpectrumTable& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_DOUBLE_EQ(a.wavelengths()[i], b.wavelengths()[i]);
    EXPECT_DOUBLE_EQ(a.values()[i], b.values()[i]);
  }
}

TEST_F(SpectrumValue, BuiltInNamesMatchWithoutCase) {
  SpectrumTable t = resolve("\"fl11\"");
  EXPECT_EQ(t.name(), "FL11");
  expectSameTable(t, catalog().loadSpectrum("FL11"));
  expectSameTable(resolve("\"Sodium-LPS\""), catalog().loadSpectrum("sodium-lps"));
}

TEST_F(SpectrumValue, CsvFilesResolveAgainstTheSceneFolder) {
  dir_.write("lamps/led.csv", "wavelength_nm,value\n400,0.5\n600,1.5\n");
  SpectrumTable t = resolve("\"lamps/led.csv\"");
  EXPECT_DOUBLE_EQ(t.eval(500.0), 1.0);
  std::string absolute = (dir_.path() / "lamps" / "led.csv").string();
  expectSameTable(resolve("\"" + absolute + "\""), t);
  expectSameTable(resolve(R"({"file": "lamps/led.csv"})"), t);
  dir_.write("UPPER.CSV", "wavelength_nm,value\n400,0.5\n600,1.5\n");
  expectSameTable(resolve("\"UPPER.CSV\""), t);  // the extension in any case
}

TEST_F(SpectrumValue, CsvColumnIsChosenByName) {
  dir_.write("cmf.csv", "wavelength_nm,x_bar,y_bar,z_bar\n400,1,2,3\n700,4,5,6\n");
  SpectrumTable y = resolve(R"({"file": "cmf.csv", "column": "y_bar"})");
  EXPECT_DOUBLE_EQ(y.eval(400.0), 2.0);
  EXPECT_DOUBLE_EQ(y.eval(700.0), 5.0);
}

TEST_F(SpectrumValue, InlineTableIsLinearBetweenItsRows) {
  SpectrumTable t = resolve("[[400, 0.1], [500, 0.5], [650, 0.2]]", SpectrumRole::kReflectance);
  EXPECT_EQ(t.size(), 3u);
  EXPECT_DOUBLE_EQ(t.eval(450.0), 0.3);
  EXPECT_DOUBLE_EQ(t.eval(399.0), 0.0);  // zero outside, like every table
}

TEST_F(SpectrumValue, NumberIsAConstantOverTheVisibleRange) {
  SpectrumTable t = resolve("0.25", SpectrumRole::kReflectance);
  EXPECT_DOUBLE_EQ(t.minLambda(), 360.0);
  EXPECT_DOUBLE_EQ(t.maxLambda(), 830.0);
  EXPECT_DOUBLE_EQ(t.eval(555.0), 0.25);
  EXPECT_DOUBLE_EQ(resolve("1", SpectrumRole::kReflectance).maxValue(), 1.0);  // 1 is allowed
}

TEST_F(SpectrumValue, BlackbodyIsPlanckNormalisedToItsPeak) {
  SpectrumTable t = resolve(R"({"blackbody": 2700})");
  expectSameTable(t, blackbodySpectrum(2700.0));
  EXPECT_DOUBLE_EQ(t.maxValue(), 1.0);
}

TEST_F(SpectrumValue, RgbReflectanceRoundTripsThroughColorimetry) {
  SpectrumTable t = resolve(R"({"rgb": [0.8, 0.1, 0.1]})", SpectrumRole::kReflectance);
  Tristimulus xyz = reflectanceXyz(t, catalog().loadSpectrum("D65"), catalog().loadSensor("CIE1931-2"));
  Vector3d rgb = multiply(resolver_.upsampler().xyzToRgb(), Vector3d{xyz.X / 100, xyz.Y / 100, xyz.Z / 100});
  EXPECT_NEAR(rgb[0], 0.8, 1e-3);
  EXPECT_NEAR(rgb[1], 0.1, 1e-3);
  EXPECT_NEAR(rgb[2], 0.1, 1e-3);
  EXPECT_LE(t.maxValue(), 1.0);
  EXPECT_GE(t.minValue(), 0.0);
  EXPECT_EQ(t.size(), 471u);
}

TEST_F(SpectrumValue, RgbEmissionIsD65TimesTheFittedSigmoid) {
  // S = D65 · s · max / D65(560), so M · ∫ S x̄ · D65(560) / ∫ D65 ȳ gives rgb back,
  // including components above 1.
  const SpectrumTable d65 = catalog().loadSpectrum("D65");
  const Sensor cmf = catalog().loadSensor("CIE1931-2");
  SpectrumTable s = resolve(R"({"rgb": [2.0, 1.0, 0.5]})");
  double k = d65.eval(560.0) / integrateProduct(d65, cmf.channels()[1].response);
  Vector3d xyz{k * integrateProduct(s, cmf.channels()[0].response),
               k * integrateProduct(s, cmf.channels()[1].response),
               k * integrateProduct(s, cmf.channels()[2].response)};
  Vector3d rgb = multiply(resolver_.upsampler().xyzToRgb(), xyz);
  EXPECT_NEAR(rgb[0], 2.0, 2e-3);
  EXPECT_NEAR(rgb[1], 1.0, 2e-3);
  EXPECT_NEAR(rgb[2], 0.5, 2e-3);
  // White light is D65 itself.
  SpectrumTable white = resolve(R"({"rgb": [1, 1, 1]})");
  for (double l : {400.0, 500.0, 560.0, 700.0})
    EXPECT_NEAR(white.eval(l), d65.eval(l) / d65.eval(560.0), 1e-12);
}

TEST_F(SpectrumValue, ScaleMultipliesAnyFormAndNests) {
  SpectrumTable t = resolve(R"({"spectrum": "D65", "scale": 0.01})");
  const SpectrumTable d65 = catalog().loadSpectrum("D65");
  EXPECT_DOUBLE_EQ(t.eval(560.0), 0.01 * d65.eval(560.0));
  SpectrumTable nested =
      resolve(R"({"spectrum": {"spectrum": 0.5, "scale": 2}, "scale": 0.25})", SpectrumRole::kReflectance);
  EXPECT_DOUBLE_EQ(nested.eval(600.0), 0.25);
  // Scaling a spectrum above 1 down into [0, 1] makes a valid reflectance.
  EXPECT_DOUBLE_EQ(resolve(R"({"spectrum": 40, "scale": 0.02})", SpectrumRole::kReflectance).maxValue(), 0.8);
}

TEST_F(SpectrumValue, OpticalConstantsMustCoverTheVisibleRange) {
  SpectrumTable eta = resolve("[[300, 0.2], [900, 0.3]]", SpectrumRole::kOpticalConstant);
  EXPECT_DOUBLE_EQ(eta.eval(600.0), 0.25);
  EXPECT_NO_THROW(resolve("0.2", SpectrumRole::kOpticalConstant));
}

}  // namespace
}  // namespace phosphor
