#pragma once
// The re-emission of a fluorescent surface (docs/fluorescence.md §1): of
// the light absorbed at an excitation wavelength μ, a fraction q of the
// photons is re-emitted at longer wavelengths λ > μ only (the Stokes rule),
// with the radiant spectral shape e(λ) cut below μ and renormalised:
//
//   κ(μ → λ) = q a(μ) μ e(λ) / N(μ) · [μ < λ],   N(μ) = ∫_{λ>μ} e(λ) λ dλ,
//
// so that the re-emitted exitance is M(λ) = ∫ κ(μ → λ) E(μ) dμ for
// irradiance E, and ∫ κ(μ → λ) λ dλ = q a(μ) μ (photons are conserved,
// times q). Where N(μ) = 0 (nothing of e above μ), nothing is re-emitted.
// N is exact: e(λ) λ is quadratic between e's rows, integrated by Simpson's
// rule, which is exact for it.

#include <optional>
#include <vector>

#include "spectrum_table.h"

namespace phosphor {

class StokesEmission {
 public:
  // excitation a(μ) in [0, 1], emission e(λ) ≥ 0 with ∫ e λ dλ > 0, yield q
  // in [0, 1]. Throws std::invalid_argument naming what is wrong.
  StokesEmission(SpectrumTable excitation, SpectrumTable emission, double quantumYield);

  // N(μ) = ∫_{λ>μ} e(λ) λ dλ, in nm² times e's unit.
  double normalisation(double mu) const;
  // κ(μ → λ) per nm of μ; 0 unless μ < λ and N(μ) > 0.
  double kappa(double mu, double lambda) const;
  // The factor of κ that depends on μ alone, q a(μ) μ / N(μ) (0 where N = 0),
  // so that κ(μ → λ) = excitationFactor(μ) e(λ) for λ > μ.
  double excitationFactor(double mu) const;

  // Above this wavelength N = 0: no excitation there re-emits anything (the
  // last row of e with a positive value).
  double excitationLimit() const { return excitationLimit_; }
  const SpectrumTable& excitation() const { return excitation_; }
  const SpectrumTable& emission() const { return emission_; }
  double quantumYield() const { return q_; }

 private:
  SpectrumTable excitation_, emission_;
  double q_;
  std::vector<double> tail_;  // tail_[i] = ∫ from e's row i to its last row of e(λ) λ dλ
  double excitationLimit_ = 0.0;
};

// The first wavelength at which reflectance + excitation exceeds 1 (a
// surface cannot return more than it receives), or nothing. Both tables are
// linear between the union of their rows, so those rows are checked, with
// each table's value at its own ends (it is zero just outside).
std::optional<double> firstWavelengthAboveOne(const SpectrumTable& reflectance, const SpectrumTable& excitation);

}  // namespace phosphor
