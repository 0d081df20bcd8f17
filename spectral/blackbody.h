#pragma once
// Planck's law for a black body, with the exact SI constants of the 2019
// redefinition (CODATA 2018).

#include "spectrum_table.h"

namespace phosphor {

inline constexpr double kPlanckConstant = 6.62607015e-34;  // h, J·s
inline constexpr double kSpeedOfLight = 299792458.0;       // c, m/s
inline constexpr double kBoltzmannConstant = 1.380649e-23; // k_B, J/K
// Wien's displacement constant b = h c / (k_B x), x the root of x = 5(1 − e^−x),
// in nm·K: λ_max = b / T.
inline constexpr double kWienDisplacementNmK = 2.897771955e6;

// Spectral radiance B_λ(λ, T) = 2hc²/λ⁵ / (exp(hc/(λ k_B T)) − 1), in
// W·m⁻²·sr⁻¹·nm⁻¹, for λ in nm and T in kelvin.
double planckRadiance(double lambdaNm, double kelvin);

// B_λ(·, T) tabulated every 0.5 nm over 360–830 nm and divided by its largest
// tabulated value, so the table peaks at exactly 1: at Wien's λ_max when that
// lies in the range, otherwise at 360 nm (hot) or 830 nm (cool). Computed in
// log space, so any finite T > 0 works. Throws std::invalid_argument otherwise.
SpectrumTable blackbodySpectrum(double kelvin);

}  // namespace phosphor
