// The fluorescent re-emission kernel (docs/fluorescence.md §1) against
// closed forms and against a brute-force quadrature in double precision
// that knows nothing of the tables' rows.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "spectral/stokes_emission.h"
#include "support/spectrum_fixtures.h"

namespace phosphor {
namespace {

using test::midpointIntegral;

SpectrumTable gaussianBand(double centre, double sigma, double halfWidth) {
  return test::gaussianBand(centre, sigma, halfWidth, 0.1);
}

// The brightener: excitation 0.9 on 340-390 nm.
SpectrumTable excitationBox() {
  return SpectrumTable({339.9, 340.0, 390.0, 390.1}, {0.0, 0.9, 0.9, 0.0}, "excitation");
}

TEST(StokesEmission, UnderALineTheExitanceIsTheClosedForm) {
  // 365 nm absorbed with a = 0.9, re-emitted at 445 nm with q = 0.8: the
  // whole re-emitted power per unit irradiance at 365 nm is
  // q a 365 / 445, because ∫ e λ / ∫ e = 445 for a band symmetric about it.
  StokesEmission s(excitationBox(), gaussianBand(445.0, 12.0, 60.0), 0.8);
  double perIrradiance = midpointIntegral([&](double l) { return s.kappa(365.0, l); }, 380.0, 510.0, 200000);
  EXPECT_NEAR(perIrradiance, 0.8 * 0.9 * 365.0 / 445.0, 1e-7);
}

TEST(StokesEmission, PhotonsAreConservedTimesTheYield) {
  // ∫ κ(μ → λ) λ dλ = q a(μ) μ wherever anything is re-emitted, including
  // μ inside the emission band, where the Stokes rule cuts it.
  SpectrumTable emission({400, 430, 450, 470, 520, 600}, {0.0, 0.6, 1.0, 0.8, 0.3, 0.0}, "band");
  SpectrumTable excitation({300, 380, 460, 500}, {0.2, 0.7, 0.5, 0.1}, "absorption");
  StokesEmission s(excitation, emission, 0.65);
  for (double mu : {310.0, 365.0, 399.0, 412.5, 450.0, 471.3, 499.0}) {
    // From μ up, so that the rule never straddles the Stokes cut.
    double photons = midpointIntegral([&](double l) { return s.kappa(mu, l) * l; }, std::max(mu, 390.0), 610.0, 400000);
    EXPECT_NEAR(photons, 0.65 * excitation.eval(mu) * mu, 1e-6 * mu) << "mu = " << mu;
  }
}

TEST(StokesEmission, TheNormalisationIsExact) {
  SpectrumTable emission({400, 430, 450, 470, 520, 600}, {0.0, 0.6, 1.0, 0.8, 0.3, 0.0}, "band");
  StokesEmission s(excitationBox(), emission, 1.0);
  for (double mu : {350.0, 400.0, 415.0, 450.0, 511.7, 599.0}) {
    double lo = std::max(mu, 400.0);
    double brute = midpointIntegral([&](double l) { return emission.eval(l) * l; }, lo, 600.0, 400000);
    EXPECT_NEAR(s.normalisation(mu), brute, 1e-7 * s.normalisation(350.0)) << "mu = " << mu;
  }
  EXPECT_EQ(s.normalisation(600.0), 0.0);
  EXPECT_EQ(s.normalisation(700.0), 0.0);
}

TEST(StokesEmission, NothingIsReEmittedAtOrBelowTheExcitation) {
  StokesEmission s(excitationBox(), gaussianBand(445.0, 12.0, 60.0), 0.8);
  EXPECT_EQ(s.kappa(365.0, 365.0), 0.0);
  EXPECT_EQ(s.kappa(365.0, 300.0), 0.0);
  EXPECT_GT(s.kappa(365.0, 445.0), 0.0);
  // Outside the excitation band nothing is absorbed.
  EXPECT_EQ(s.kappa(420.0, 445.0), 0.0);
}

TEST(StokesEmission, ExcitationAboveTheEmissionReEmitsNothing) {
  // Absorbed at 560 nm, where e has nothing above: N = 0 and κ = 0, not a
  // division by zero.
  SpectrumTable excitation({500, 600}, {0.5, 0.5}, "absorption");
  SpectrumTable emission({420, 450, 480, 550}, {0.0, 1.0, 0.0, 0.0}, "band with a zero tail");
  StokesEmission s(excitation, emission, 1.0);
  EXPECT_EQ(s.excitationLimit(), 480.0);
  EXPECT_EQ(s.excitationFactor(560.0), 0.0);
  EXPECT_EQ(s.kappa(560.0, 570.0), 0.0);
  EXPECT_TRUE(std::isfinite(s.excitationFactor(479.999)));
}

TEST(StokesEmission, RefusesWhatCannotBePhysical) {
  SpectrumTable band = gaussianBand(445.0, 12.0, 60.0);
  EXPECT_THROW(StokesEmission(excitationBox(), band, 1.5), std::invalid_argument);
  EXPECT_THROW(StokesEmission(excitationBox(), band, -0.1), std::invalid_argument);
  EXPECT_THROW(StokesEmission(excitationBox(), SpectrumTable::constant(0.0, 400, 500, "dark"), 0.5),
               std::invalid_argument);
  EXPECT_THROW(StokesEmission(SpectrumTable::constant(1.2, 300, 400, "too much"), band, 0.5),
               std::invalid_argument);
}

TEST(StokesEmission, ReflectancePlusExcitationAboveOneIsFoundAtItsWavelength) {
  // 0.9 of excitation up to 390 nm against a reflectance of 0.05 there: at
  // most 0.95. Moved up to 420 nm, where the reflectance is 0.135, it is
  // not; the first row past 1 is 420 nm (at 400 nm the sum is 0.98).
  SpectrumTable reflectance({380, 400, 700}, {0.02, 0.08, 0.9}, "paper");
  EXPECT_FALSE(firstWavelengthAboveOne(reflectance, excitationBox()));
  SpectrumTable late({339.9, 340.0, 420.0, 420.1}, {0.0, 0.9, 0.9, 0.0}, "late excitation");
  std::optional<double> at = firstWavelengthAboveOne(reflectance, late);
  ASSERT_TRUE(at);
  EXPECT_EQ(*at, 420.0);
}

}  // namespace
}  // namespace phosphor
