#pragma once
// Colorimetry of spectrum tables under a three-channel observer (CIE 015:2018
// §7). Integrals are exact over the union of breakpoints
// (spectrum_integral.h), with every table zero outside its own range.

#include "sensor.h"
#include "spectrum_table.h"

namespace phosphor {

// Maximum luminous efficacy of photopic vision, lm/W (CIE 015:2018, for the
// 1931 ȳ = V(λ) observer).
inline constexpr double kKm = 683.002;

struct Tristimulus { double X = 0, Y = 0, Z = 0; };
struct Chromaticity { double x = 0, y = 0; };

// The observer's three channels, in order, are x̄, ȳ, z̄. Throws
// std::invalid_argument for a sensor without exactly three channels.
//
// A light source normalised so that Y = 100: X = k ∫ S x̄, k = 100 / ∫ S ȳ.
Tristimulus relativeXyz(const SpectrumTable& source, const Sensor& observer);
// A reflectance under an illuminant, Y = 100 for the perfect reflector:
// X = k ∫ R S x̄, k = 100 / ∫ S ȳ.
Tristimulus reflectanceXyz(const SpectrumTable& reflectance, const SpectrumTable& illuminant,
                           const Sensor& observer);
// Absolute: X = K_m ∫ L x̄. Spectral radiance in W·m⁻²·sr⁻¹·nm⁻¹ gives Y in
// cd/m²; spectral irradiance in W·m⁻²·nm⁻¹ gives Y in lux.
Tristimulus absoluteXyz(const SpectrumTable& spectrum, const Sensor& observer);

// x = X/(X+Y+Z), y = Y/(X+Y+Z); (0, 0) for black.
Chromaticity chromaticity(const Tristimulus& xyz);

}  // namespace phosphor
