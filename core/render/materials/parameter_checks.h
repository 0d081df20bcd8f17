#pragma once
// Validation shared by the material constructors: the wavelength range over
// which material data must be defined, and the checks every material applies
// to its description. Each check throws std::invalid_argument with a one-line
// message naming the parameter; nothing here runs on the hot path.

#include <string>

#include "spectral/spectrum_table.h"

namespace phosphor {

// Material parameters (IOR, conductor η and k) must be defined over this
// range, the support of every built-in wavelength distribution and sensor.
inline constexpr double kMaterialLambdaMinNm = 360.0;
inline constexpr double kMaterialLambdaMaxNm = 830.0;

// The table's own range contains [360, 830] nm (outside its range a table is
// zero, which is not a usable IOR or extinction coefficient).
void requireCoversMaterialRange(const SpectrumTable& table, const std::string& what);

// Every value of the table lies in [lo, hi].
void requireValuesWithin(const SpectrumTable& table, double lo, double hi, const std::string& what);

// GGX roughness α: finite and ≥ 0 (0 means smooth).
void requireValidRoughness(float roughness, const std::string& what);

}  // namespace phosphor
