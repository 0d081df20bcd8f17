// The photometric readers and table (spectral/photometry/) against closed
// forms: the flux of isotropic and cosine distributions, the cosine
// reproduced between 1-degree samples, symmetry expansion equal to the
// full table, the editions, the frames of types A, B and C.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "spectral/input_error.h"
#include "spectral/photometry/photometric_file.h"
#include "support/photometry_fixtures.h"

namespace phosphor {
namespace {

using testing_support::angleRange;
using testing_support::IesSpec;
using testing_support::iesText;
using testing_support::LdtSpec;
using testing_support::ldtText;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

PhotometricFile ies(const IesSpec& spec) { return parseIesFile(iesText(spec), "test.ies"); }
PhotometricFile ldt(const LdtSpec& spec) { return parseEulumdatFile(ldtText(spec), "test.ldt"); }

IesSpec cosineLobe(double step, double i0) {
  IesSpec s;
  s.vertical = angleRange(0.0, 90.0, step);
  s.horizontal = {0.0};
  s.candela = [i0](double, double v) { return v >= 90.0 ? 0.0 : i0 * std::cos(v * kDeg); };
  return s;
}

TEST(Photometry, AnIsotropicFileIntegratesToFourPiTimesItsIntensity) {
  IesSpec s;
  s.vertical = angleRange(0.0, 180.0, 7.5);
  s.horizontal = angleRange(0.0, 360.0, 30.0);
  s.candela = [](double, double) { return 1000.0; };
  PhotometricFile f = ies(s);
  // The constant interpolant is integrated exactly: rounding only.
  EXPECT_NEAR(f.table.luminousFlux(), 4.0 * kPi * 1000.0, 1e-9 * 4.0 * kPi * 1000.0);
  EXPECT_DOUBLE_EQ(f.table.intensity({0.3, -0.2, 0.9}), 1000.0);
  ASSERT_TRUE(f.ratedLumens.has_value());
  EXPECT_DOUBLE_EQ(*f.ratedLumens, 1000.0);
}

TEST(Photometry, ACosineLobeIntegratesToPiTimesItsPeak) {
  // The exact integral of the bilinear interpolant of I0 cos(g) on a
  // 1-degree grid differs from pi I0 by O(h^2): 2.5e-5 relative
  // (h^2 / 12), so 1e-4; on a quarter-degree grid 16 times less.
  double i0 = 2500.0;
  EXPECT_NEAR(ies(cosineLobe(1.0, i0)).table.luminousFlux() / (kPi * i0), 1.0, 1e-4);
  EXPECT_NEAR(ies(cosineLobe(0.25, i0)).table.luminousFlux() / (kPi * i0), 1.0, 1e-5);
}

TEST(Photometry, AOneDegreeCosineTableReproducesTheCosineWithin1e4) {
  PhotometricFile f = ies(cosineLobe(1.0, 1.0));
  std::mt19937_64 rng(18);
  std::normal_distribution<double> normal;
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    LocalDirection d{normal(rng), normal(rng), normal(rng)};
    double length = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    double cosGamma = -d.z / length;  // nadir is -z
    worst = std::max(worst, std::abs(f.table.intensity(d) - std::max(cosGamma, 0.0)));
  }
  // Between the samples too: the midpoints are where linear interpolation is worst.
  for (double g = 0.5; g < 90.0; g += 1.0)
    worst = std::max(worst, std::abs(f.table.intensityAt(123.0, g) - std::cos(g * kDeg)));
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(worst, 1e-5);  // the bound is not met by a table of constants
}

TEST(Photometry, TypeCFrameIsNadirDownAndC0AlongX) {
  IesSpec s;
  s.vertical = angleRange(0.0, 180.0, 45.0);
  s.horizontal = angleRange(0.0, 360.0, 90.0);
  s.candela = [](double h, double v) { return h == 360.0 ? v : h + v; };  // C360 = C0
  PhotometricTable t = ies(s).table;
  EXPECT_NEAR(t.intensity({1, 0, -1}), 45.0, 1e-9);        // C0, gamma 45
  EXPECT_NEAR(t.intensity({0, 1, -1}), 90.0 + 45.0, 1e-9);  // C90 is +y
  EXPECT_NEAR(t.intensity({0, -1, 1}), 270.0 + 135.0, 1e-9);
  EXPECT_NEAR(t.intensity({0, 0, -1}), 0.0, 1e-9);  // nadir
}

TEST(Photometry, TypesAAndBCoverTheFrontHemisphereInTheirFrames) {
  for (int type : {2, 3}) {
    IesSpec s;
    s.type = type;
    s.vertical = angleRange(-90.0, 90.0, 10.0);
    s.horizontal = angleRange(-90.0, 90.0, 15.0);
    s.candela = [](double, double) { return 100.0; };
    PhotometricTable t = ies(s).table;
    SCOPED_TRACE(type);
    // Isotropic over H, V in [-90, 90]: the hemisphere x >= 0.
    EXPECT_NEAR(t.luminousFlux(), 2.0 * kPi * 100.0, 1e-9);
    EXPECT_DOUBLE_EQ(t.intensity({1, 0.2, -0.3}), 100.0);
    EXPECT_DOUBLE_EQ(t.intensity({-1, 0.2, -0.3}), 0.0);
    // The direction of an angle pair reads back that pair.
    IesSpec w = s;
    w.candela = [](double h, double v) { return 200.0 + h + 0.5 * v; };
    PhotometricTable u = ies(w).table;
    for (double h : {-75.0, -20.0, 0.0, 33.0, 80.0})
      for (double v : {-60.0, 0.0, 10.0, 45.0})
        EXPECT_NEAR(u.intensity(u.direction(h, v)), 200.0 + h + 0.5 * v, 1e-9) << h << " " << v;
  }
  // The axes: type A's V is elevation (z), type B's H is towards +y.
  IesSpec a;
  a.type = 3;
  a.vertical = angleRange(-90.0, 90.0, 90.0);
  a.horizontal = angleRange(-90.0, 90.0, 90.0);
  a.candela = [](double h, double v) { return 1000.0 + 10.0 * h + v; };
  EXPECT_NEAR(ies(a).table.intensity({0, 0, 1}), 1000.0 + 90.0, 1e-6);   // A: V = 90 straight up
  a.type = 2;
  EXPECT_NEAR(ies(a).table.intensity({0, 1, 0}), 1000.0 + 900.0, 1e-6);  // B: H = 90 along +y
}

void expectSameTable(const PhotometricTable& a, const PhotometricTable& b) {
  ASSERT_EQ(a.horizontalDeg.size(), b.horizontalDeg.size());
  for (std::size_t i = 0; i < a.horizontalDeg.size(); ++i) EXPECT_NEAR(a.horizontalDeg[i], b.horizontalDeg[i], 1e-9);
  EXPECT_EQ(a.verticalDeg, b.verticalDeg);
  ASSERT_EQ(a.candela.size(), b.candela.size());
  for (std::size_t i = 0; i < a.candela.size(); ++i) EXPECT_NEAR(a.candela[i], b.candela[i], 1e-9 * b.candela[i]);
  EXPECT_NEAR(a.luminousFlux(), b.luminousFlux(), 1e-12 * b.luminousFlux());
}

// Distributions with exactly one symmetry each, so a wrong mirror shows.
double bilateral0(double c, double g) { return (100.0 + 40.0 * std::cos(c * kDeg) + 5.0 * std::cos(2 * c * kDeg)) * (1.5 + std::cos(g * kDeg)); }
double bilateral90(double c, double g) { return (100.0 + 40.0 * std::sin(c * kDeg) + 5.0 * std::cos(2 * c * kDeg)) * (1.5 + std::cos(g * kDeg)); }
double quadrant(double c, double g) { return (100.0 + 30.0 * std::cos(2 * c * kDeg)) * (1.5 + std::cos(g * kDeg)); }

TEST(Photometry, IesSymmetryExpansionEqualsTheFullTable) {
  struct Case {
    double (*f)(double, double);
    double from, to;
    PhotometricSymmetry symmetry;
  };
  for (Case c : {Case{bilateral0, 0, 180, PhotometricSymmetry::Bilateral0_180},
                 Case{bilateral90, 90, 270, PhotometricSymmetry::Bilateral90_270},
                 Case{quadrant, 0, 90, PhotometricSymmetry::Quadrant}}) {
    IesSpec full, half;
    full.vertical = half.vertical = angleRange(0.0, 180.0, 10.0);
    full.horizontal = angleRange(0.0, 360.0, 22.5);
    half.horizontal = angleRange(c.from, c.to, 22.5);
    full.candela = half.candela = [f = c.f](double h, double v) { return f(h, v); };
    PhotometricFile expanded = ies(half);
    EXPECT_EQ(expanded.table.symmetry, c.symmetry);
    expectSameTable(expanded.table, ies(full).table);
  }
  IesSpec axial, round;
  axial.vertical = round.vertical = angleRange(0.0, 180.0, 10.0);
  axial.horizontal = {0.0};
  round.horizontal = {0.0, 360.0};
  axial.candela = round.candela = [](double, double v) { return 50.0 + v; };
  expectSameTable(ies(axial).table, ies(round).table);
}

TEST(Photometry, EulumdatSymmetryExpansionEqualsTheFullTable) {
  struct Case {
    double (*f)(double, double);
    int isym;
  };
  for (Case c : {Case{bilateral0, 2}, Case{bilateral90, 3}, Case{quadrant, 4}}) {
    LdtSpec full, stored;
    full.cdPerKlm = stored.cdPerKlm = c.f;
    stored.isym = c.isym;
    SCOPED_TRACE(c.isym);
    expectSameTable(ldt(stored).table, ldt(full).table);
  }
  // Isym 1 keeps one plane (C0 and C360): the same values everywhere.
  LdtSpec full, axial;
  full.cdPerKlm = axial.cdPerKlm = [](double, double g) { return 80.0 + g; };
  axial.isym = 1;
  PhotometricTable a = ldt(axial).table, b = ldt(full).table;
  EXPECT_EQ(a.horizontalDeg, (std::vector<double>{0.0, 360.0}));
  for (LocalDirection d : {LocalDirection{1, 2, -3}, LocalDirection{-1, 0.1, 0.4}, LocalDirection{0.3, -1, 0}})
    EXPECT_NEAR(a.intensity(d), b.intensity(d), 1e-9);
  EXPECT_NEAR(a.luminousFlux(), b.luminousFlux(), 1e-12 * b.luminousFlux());
}

TEST(Photometry, EulumdatIntensitiesAreScaledByTheLampFluxAndFactor) {
  LdtSpec s;
  s.isym = 1;
  s.lampFlux = 2000.0;
  s.factor = 1.25;
  s.cdPerKlm = [](double, double) { return 100.0; };
  PhotometricFile f = ldt(s);
  EXPECT_NEAR(f.table.intensity({0, 0, -1}), 100.0 * 2.0 * 1.25, 1e-9);
  ASSERT_TRUE(f.ratedLumens.has_value());
  EXPECT_DOUBLE_EQ(*f.ratedLumens, 2000.0);
  EXPECT_NEAR(f.openingLengthM, 0.5, 1e-12);
  s.lamps = -1;  // absolute photometry
  EXPECT_FALSE(ldt(s).ratedLumens.has_value());
}

TEST(Photometry, EveryIesEditionParsesToTheSameTable) {
  IesSpec s = cosineLobe(5.0, 700.0);
  PhotometricTable reference = ies(s).table;
  for (auto [line, format] : {std::pair{"IESNA:LM-63-1995", "IES LM-63-1995"},
                              std::pair{"IESNA:LM-63-2002", "IES LM-63-2002"},
                              std::pair{"IES:LM-63-2019", "IES LM-63-2019"}, std::pair{"IESNA91", "IES LM-63-1991"}}) {
    s.editionLine = line;
    PhotometricFile f = ies(s);
    EXPECT_EQ(f.format, format);
    expectSameTable(f.table, reference);
    ASSERT_EQ(f.keywords.size(), 2u);
    EXPECT_EQ(f.keywords[0].first, "TEST");
  }
  s.editionLine = "";
  s.keywords = "Some 1986 luminaire\nfree text, no keywords\n";
  PhotometricFile old = ies(s);
  EXPECT_EQ(old.format, "IES LM-63-1986 (unlabelled)");
  expectSameTable(old.table, reference);
}

TEST(Photometry, AbsolutePhotometryHasNoRatedLumens) {
  IesSpec s = cosineLobe(5.0, 700.0);
  s.lumensPerLamp = -1.0;
  EXPECT_FALSE(ies(s).ratedLumens.has_value());
}

std::string errorOf(const std::string& text, bool eulumdat = false) {
  try {
    eulumdat ? parseEulumdatFile(text, "bad") : parseIesFile(text, "bad.ies");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Photometry, BadIesFilesNameTheLineAndField) {
  IesSpec s = cosineLobe(30.0, 10.0);  // vertical 0 30 60 90 on line 7, candela on 9
  std::string good = iesText(s);
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  EXPECT_EQ(errorOf(replaced("TILT=NONE", "TILT=INCLUDE")),
            "bad.ies:4: TILT=INCLUDE is not supported: only TILT=NONE (tilt tables for lamps that change output with "
            "their angle are not read)");
  EXPECT_EQ(errorOf(replaced("0 30 60 90", "0 60 30 90")),
            "bad.ies:7: vertical angle 3 of 4 is 30, not greater than the one before (60): angles must increase");
  EXPECT_NE(errorOf(replaced("10 8.66", "10 -8.66")).find("bad.ies:9: candela value 2 of 4"), std::string::npos);
  EXPECT_NE(errorOf(replaced("10 8.6602540378443873", "10 nan")).find("bad.ies:9: candela value 2 of 4 (horizontal 0, vertical 30): "
                                                  "'nan' is not finite"),
            std::string::npos);
  EXPECT_NE(errorOf(good + "7\n").find("bad.ies:10: trailing data '7'"), std::string::npos);
  EXPECT_NE(errorOf(good.substr(0, good.size() - 12)).find("the file ends before candela value"), std::string::npos);
  EXPECT_NE(errorOf(replaced("[TEST]", "TEST")).find("bad.ies:2: expected a [KEYWORD] line"), std::string::npos);
  EXPECT_NE(errorOf(replaced("1 1000 1 4 1 1", "1 1000 1 4 1 4")).find("bad.ies:5: photometric type must be"),
            std::string::npos);
  EXPECT_EQ(errorOf(replaced("1 1000 1 4", "1 1000 +-1 4")), "bad.ies:5: candela multiplier: '+-1' is not a number");
  EXPECT_EQ(errorOf(replaced("1 1000 1 4", "1 +1000 1 4")), "(no error)");
  s.horizontal = {0.0, 45.0};
  EXPECT_NE(errorOf(iesText(s)).find("the last type C horizontal angle must be 0, 90, 180 or 360"), std::string::npos);
}

TEST(Photometry, BadEulumdatFilesNameTheLineAndField) {
  LdtSpec s;
  s.isym = 4;
  s.cdPerKlm = quadrant;
  std::string good = ldtText(s);
  EXPECT_EQ(errorOf(good, true), "(no error)");
  EXPECT_NE(errorOf(good + "12\n", true).find("trailing data '12' after the 259 intensities"), std::string::npos);
  std::string isym9 = good;
  isym9.replace(isym9.find("\n4\n"), 3, "\n9\n");
  EXPECT_EQ(errorOf(isym9, true), "bad:3: Isym (symmetry indicator) must be a whole number in [0, 4], found 9");
  EXPECT_NE(errorOf(good.substr(0, good.size() - 40), true).find("the file ends before intensity at C 90"),
            std::string::npos);
}

}  // namespace
}  // namespace phosphor
