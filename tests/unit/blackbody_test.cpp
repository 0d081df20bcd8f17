// Planck's law: Wien's displacement law for the tabulated peak, the
// Stefan-Boltzmann law for the absolute radiance, and the table's layout.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "spectral/blackbody.h"

namespace phosphor {
namespace {

double peakWavelength(const SpectrumTable& t) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t.values()[i] > t.values()[best]) best = i;
  return t.wavelengths()[best];
}

TEST(Blackbody, TableIsHalfNanometreSteps360To830PeakingAtOne) {
  SpectrumTable t = blackbodySpectrum(2700.0);
  EXPECT_EQ(t.size(), 941u);
  EXPECT_DOUBLE_EQ(t.minLambda(), 360.0);
  EXPECT_DOUBLE_EQ(t.maxLambda(), 830.0);
  EXPECT_DOUBLE_EQ(t.wavelengths()[1] - t.wavelengths()[0], 0.5);
  EXPECT_DOUBLE_EQ(t.maxValue(), 1.0);
  EXPECT_GT(t.minValue(), 0.0);
}

TEST(Blackbody, PeakFollowsWiensDisplacementLaw) {
  // λ_max = 2.897771955e6 nm·K / T lies in [360, 830] nm for 3492 K ≤ T ≤ 8049 K.
  for (double kelvin : {3600.0, 4000.0, 5000.0, 5778.0, 6504.0, 7500.0, 8000.0}) {
    SCOPED_TRACE(kelvin);
    double wien = 2.897771955e6 / kelvin;
    EXPECT_NEAR(peakWavelength(blackbodySpectrum(kelvin)), wien, 0.25 + 1e-9);
  }
  EXPECT_DOUBLE_EQ(peakWavelength(blackbodySpectrum(2000.0)), 830.0);   // peak beyond the range
  EXPECT_DOUBLE_EQ(peakWavelength(blackbodySpectrum(20000.0)), 360.0);  // peak below it
}

TEST(Blackbody, RadianceIntegratesToStefanBoltzmann) {
  // ∫ B_λ dλ = σ T⁴ / π, σ = 2π⁵k⁴/(15 h³ c²) = 5.670374419e-8 W·m⁻²·K⁻⁴.
  const double kelvin = 5000.0, sigma = 5.670374419e-8;
  double sum = 0.0, step = 0.5;
  for (double l = 10.0; l < 200000.0; l += step) sum += step * planckRadiance(l + 0.5 * step, kelvin);
  EXPECT_NEAR(sum / (sigma * std::pow(kelvin, 4) / std::numbers::pi), 1.0, 1e-5);
}

TEST(Blackbody, ExtremeTemperaturesStayFiniteAndInvalidOnesThrow) {
  SpectrumTable cold = blackbodySpectrum(50.0);  // e^x would overflow without log space
  EXPECT_DOUBLE_EQ(cold.maxValue(), 1.0);
  EXPECT_DOUBLE_EQ(peakWavelength(cold), 830.0);
  EXPECT_DOUBLE_EQ(blackbodySpectrum(1e7).maxValue(), 1.0);
  EXPECT_THROW(blackbodySpectrum(0.0), std::invalid_argument);
  EXPECT_THROW(blackbodySpectrum(-100.0), std::invalid_argument);
  EXPECT_THROW(blackbodySpectrum(NAN), std::invalid_argument);
}

}  // namespace
}  // namespace phosphor
