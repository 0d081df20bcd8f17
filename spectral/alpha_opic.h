#pragma once
// Lighting-study quantities of CIE S 026:2018 (α-opic metrology).
//
// A lighting sensor measures irradiance through the photopic V(λ) (scaled
// by K_m: illuminance in lx) and the five α-opic action spectra s_α(λ)
// (α-opic irradiance in W·m⁻²). The α-opic equivalent daylight (D65)
// illuminance is
//
//   E_v,α^D65 = E_α / K_α,v^D65,   K_α,v^D65 = ∫ s_α D65 / (K_m ∫ V D65),
//
// the illuminance of D65 that would give the same α-opic irradiance; for
// melanopic, the melanopic EDI. K_α,v^D65 is computed here from the shipped
// tables (the unit test checks it against the standard's Table 4 values).

#include <array>
#include <string>

#include "spectral/sensor.h"
#include "spectral/spectrum_catalog.h"

namespace phosphor {

inline constexpr std::array<const char*, 5> kAlphaOpicChannels = {"s_cone", "m_cone", "l_cone", "rhodopic",
                                                                  "melanopic"};

// Channels "photopic" (lx, K_m applied) and the five α-opic (W·m⁻²), from
// the catalogue's V and alpha-opic tables.
Sensor lightingSensor(const SpectrumCatalog& catalog);

// K_α,v^D65 in W/lm for each of kAlphaOpicChannels, from the sensor's own
// tables and the catalogue's D65.
std::array<double, 5> alphaOpicDaylightEfficacy(const Sensor& lighting, const SpectrumCatalog& catalog);

}  // namespace phosphor
