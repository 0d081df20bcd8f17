// Colorimetry against independent truth: colour-science's values computed at
// data-generation time (data/spectra/fixtures/), and the CIE's published
// chromaticities of D65 and A.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "spectral/colorimetry.h"
#include "spectral/data_directory.h"
#include "spectral/spectrum_catalog.h"
#include "spectral/spectrum_integral.h"

namespace phosphor {
namespace {

const SpectrumCatalog& catalog() {
  static const SpectrumCatalog c = SpectrumCatalog::load(dataDirectory());
  return c;
}

struct Reference { std::string name; double X, Y, Z; };

std::vector<Reference> readFixture(const char* file) {
  std::ifstream in(dataDirectory() / "spectra" / "fixtures" / file);
  std::vector<Reference> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("name,", 0) == 0) continue;
    std::stringstream s(line);
    Reference r;
    std::string x, y, z;
    std::getline(s, r.name, ',');
    std::getline(s, x, ',');
    std::getline(s, y, ',');
    std::getline(s, z, ',');
    r.X = std::stod(x), r.Y = std::stod(y), r.Z = std::stod(z);
    out.push_back(r);
  }
  return out;
}

TEST(Colorimetry, MatchesColourScienceForTheFixtureSources) {
  // Same method both sides (linear interpolation, zero outside each table,
  // exact or converged integration), so they agree to 1e-4 relative.
  std::vector<Reference> refs = readFixture("xyz_reference.csv");
  ASSERT_GE(refs.size(), 5u);
  Sensor observer = catalog().loadSensor("CIE1931-2");
  for (const Reference& r : refs) {
    SCOPED_TRACE(r.name);
    Tristimulus c = relativeXyz(catalog().loadSpectrum(r.name), observer);
    EXPECT_NEAR(c.X, r.X, 1e-4 * r.X);
    EXPECT_NEAR(c.Y, r.Y, 1e-4 * r.Y);
    EXPECT_NEAR(c.Z, r.Z, 1e-4 * std::max(r.Z, 1.0));
  }
}

TEST(Colorimetry, MatchesAnIndependentExactIntegration) {
  // The data script's own numpy integration (Simpson on the breakpoint
  // union, exact for the quadratic product): the same quantity by another
  // code path, so only rounding separates them.
  std::vector<Reference> refs = readFixture("xyz_reference_exact.csv");
  ASSERT_GE(refs.size(), 5u);
  Sensor observer = catalog().loadSensor("CIE1931-2");
  for (const Reference& r : refs) {
    SCOPED_TRACE(r.name);
    Tristimulus c = relativeXyz(catalog().loadSpectrum(r.name), observer);
    EXPECT_NEAR(c.X, r.X, 1e-10 * r.X);
    EXPECT_NEAR(c.Z, r.Z, 1e-10 * std::max(r.Z, 1.0));
  }
}

TEST(Colorimetry, ChromaticitiesOfD65AndAMatchCie015) {
  // CIE 015:2018 Table 3: D65 (0.31272, 0.32903), A (0.44757, 0.40745),
  // 1931 observer. CIE sums at 5 nm; we integrate the interpolated tables
  // exactly, a difference of order 1e-5 in x and y.
  Sensor observer = catalog().loadSensor("CIE1931-2");
  Chromaticity d65 = chromaticity(relativeXyz(catalog().loadSpectrum("D65"), observer));
  EXPECT_NEAR(d65.x, 0.31272, 1e-4);
  EXPECT_NEAR(d65.y, 0.32903, 1e-4);
  Chromaticity a = chromaticity(relativeXyz(catalog().loadSpectrum("A"), observer));
  EXPECT_NEAR(a.x, 0.44757, 1e-4);
  EXPECT_NEAR(a.y, 0.40745, 1e-4);
}

TEST(Colorimetry, PerfectReflectorUnderAnIlluminantIsTheIlluminantsWhite) {
  Sensor observer = catalog().loadSensor("CIE1931-2");
  SpectrumTable d65 = catalog().loadSpectrum("D65");
  SpectrumTable white = SpectrumTable::constant(1.0, 300.0, 900.0, "white");
  Tristimulus r = reflectanceXyz(white, d65, observer), e = relativeXyz(d65, observer);
  EXPECT_NEAR(r.X, e.X, 1e-12 * e.X);
  EXPECT_DOUBLE_EQ(r.Y, 100.0);
  // A 50 % grey is half.
  EXPECT_NEAR(reflectanceXyz(white.scaled(0.5), d65, observer).Y, 50.0, 1e-12);
}

TEST(Colorimetry, AbsoluteLuminanceUsesKm) {
  // A flat 1 W·m⁻²·sr⁻¹·nm⁻¹ over the observer's range has luminance
  // K_m ∫ ȳ dλ cd/m², and scales linearly.
  Sensor observer = catalog().loadSensor("CIE1931-2");
  SpectrumTable flat = SpectrumTable::constant(1.0, 360.0, 830.0, "flat");
  double ybar = observer.channels()[1].integral;
  EXPECT_NEAR(absoluteXyz(flat, observer).Y, kKm * ybar, 1e-9 * kKm * ybar);
  EXPECT_NEAR(absoluteXyz(flat.scaled(3.0), observer).Y, 3.0 * kKm * ybar, 1e-9 * kKm * ybar);
  // ∫ ȳ of the 1 nm CIE 1931 table is 106.857 nm (CIE 015:2018).
  EXPECT_NEAR(ybar, 106.857, 0.01);
}

TEST(Colorimetry, RejectsSensorsThatAreNotObservers) {
  EXPECT_THROW(relativeXyz(catalog().loadSpectrum("D65"), catalog().loadSensor("alpha-opic")),
               std::invalid_argument);
  Chromaticity black = chromaticity({0, 0, 0});
  EXPECT_EQ(black.x, 0.0);
}

}  // namespace
}  // namespace phosphor
