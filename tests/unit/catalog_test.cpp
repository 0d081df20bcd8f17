// The shipped data: every built-in loads through the strict reader, the
// datasets the project promises are present, sensors build, and the line
// sources sit at their published wavelengths.

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "spectral/data_directory.h"
#include "spectral/input_error.h"
#include "spectral/spectrum_catalog.h"
#include "spectral/spectrum_integral.h"

namespace phosphor {
namespace {

const SpectrumCatalog& catalog() {
  static const SpectrumCatalog c = SpectrumCatalog::load(dataDirectory());
  return c;
}

TEST(Catalog, EveryEntryLoadsAndMatchesItsListedColumns) {
  ASSERT_FALSE(catalog().entries().empty());
  std::set<std::string> files;
  for (const CatalogEntry& e : catalog().entries()) {
    SCOPED_TRACE(e.name);
    SpectrumFile f = catalog().loadFile(e);
    EXPECT_EQ(f.columns, e.columns);
    EXPECT_TRUE(f.metadata.count("source")) << "no '# source:' line in " << e.file;
    EXPECT_TRUE(files.insert(e.file).second) << "file listed twice";
    for (const SpectrumTable& t : f.tables) EXPECT_GE(t.minValue(), 0.0);
  }
}

TEST(Catalog, HoldsTheDatasetsThePojectPromises) {
  std::vector<std::string> names = {"A", "D50", "D65", "E", "HP1", "HP2", "HP3", "HP4", "HP5",
                                    "LED-BH1", "LED-RGB1", "LED-V1", "LED-V2", "sodium-lps",
                                    "mercury", "laser-532", "CIE1931-2", "CIE1964-10", "V", "V'",
                                    "alpha-opic"};
  for (int i = 1; i <= 12; ++i) names.push_back("FL" + std::to_string(i));
  for (int i = 1; i <= 15; ++i) names.push_back("FL3." + std::to_string(i));
  for (int i = 1; i <= 5; ++i) names.push_back("LED-B" + std::to_string(i));
  for (const std::string& n : names) EXPECT_NE(catalog().find(n), nullptr) << n;
  int cameras = 0;
  for (const CatalogEntry& e : catalog().entries()) cameras += e.kind == "camera";
  EXPECT_GT(cameras, 0);
}

TEST(Catalog, TheTextureBasisIsItsOwnKindWithThreeColumns) {
  const CatalogEntry* e = catalog().find("srgb-basis");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->kind, "basis");
  EXPECT_EQ(e->columns, (std::vector<std::string>{"r", "g", "b"}));
}

TEST(Catalog, NamesMatchWithoutCaseAndUnknownNamesSuggestSimilarOnes) {
  EXPECT_EQ(catalog().find("fl11"), catalog().find("FL11"));
  try {
    catalog().require("FL99");
    FAIL();
  } catch (const InputError& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("'FL99'"), std::string::npos) << what;
    EXPECT_NE(what.find("FL11"), std::string::npos) << what;
  }
}

TEST(Catalog, SensorsBuildFromObserversActionSpectraAndCameras) {
  Sensor xyz = catalog().loadSensor("CIE1931-2");
  ASSERT_EQ(xyz.size(), 3u);
  EXPECT_EQ(xyz.channels()[0].name, "X");
  EXPECT_EQ(xyz.channels()[2].name, "Z");
  EXPECT_EQ(catalog().loadSensor("alpha-opic").size(), 5u);
  EXPECT_EQ(catalog().loadSensor("V").size(), 1u);
  for (const CatalogEntry& e : catalog().entries())
    if (e.kind == "camera") {
      EXPECT_EQ(catalog().loadSensor(e.name).size(), e.columns.size());
    }
  EXPECT_THROW(catalog().loadSensor("D65"), InputError);
  EXPECT_THROW(catalog().loadSpectrum("CIE1931-2"), InputError);
}

TEST(Catalog, SensorEnvelopeIntegratesToTheChannelCount) {
  // S = Σ_c s_c / ∫ s_c, so ∫ S = number of channels (DESIGN.md §2).
  for (const char* name : {"CIE1931-2", "alpha-opic"}) {
    Sensor s = catalog().loadSensor(name);
    std::vector<double> x = s.breakpoints();
    std::vector<double> v;
    for (double l : x) v.push_back(s.envelope(l));
    double integral = integrate(SpectrumTable(x, v, "envelope"));
    EXPECT_NEAR(integral, static_cast<double>(s.size()), 1e-9 * s.size()) << name;
  }
}

TEST(Catalog, PhotopicTableIsTheCie1931YBar) {
  SpectrumTable v = catalog().loadSpectrum("V");
  Sensor xyz = catalog().loadSensor("CIE1931-2");
  const SpectrumTable& ybar = xyz.channels()[1].response;
  for (double l = 380; l <= 780; l += 0.5) EXPECT_NEAR(v.eval(l), ybar.eval(l), 1e-6) << l;
}

// Line centre: the table's centroid within ±1 nm of the published line.
double centroid(const SpectrumTable& t, double centre) {
  SpectrumTable window({centre - 1.0, centre + 1.0}, {1.0, 1.0}, "window");
  SpectrumTable ramp({centre - 1.0, centre + 1.0}, {centre - 1.0, centre + 1.0}, "ramp");
  return integrateProduct(t, ramp) / integrateProduct(t, window);
}

TEST(Catalog, LineSourcesSitAtTheirPublishedWavelengths) {
  SpectrumTable hg = catalog().loadSpectrum("mercury");
  for (double line : {404.656, 435.833, 546.074, 576.960, 579.066})
    EXPECT_NEAR(centroid(hg, line), line, 1e-6) << line;
  SpectrumTable laser = catalog().loadSpectrum("laser-532");
  EXPECT_NEAR(centroid(laser, 532.0), 532.0, 1e-6);
  SpectrumTable na = catalog().loadSpectrum("sodium-lps");
  // D2 : D1 = 2 : 1, so the centroid of the doublet is (2·588.995 + 589.592)/3.
  EXPECT_NEAR(centroid(na, 589.2), (2 * 588.995 + 589.592) / 3, 1e-3);
  for (const SpectrumTable* t : {&hg, &laser, &na}) EXPECT_NEAR(integrate(*t), 1.0, 1e-9);
}

}  // namespace
}  // namespace phosphor
