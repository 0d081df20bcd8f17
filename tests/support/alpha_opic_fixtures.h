#pragma once
// α-opic daylight efficacy ratios (α-opic EDI / illuminance) of CIE
// illuminants A and F12, in the order s_cone, m_cone, l_cone, rhodopic,
// melanopic, computed by luxpy 1.12.5 (toolboxes.photbiochem.
// spd_to_aopicDER, CIE S 026 action spectra, its own CIE A and F12 tables)
// with tools/alpha_opic_fixture.py. luxpy's F12 is tabulated 380–780 nm,
// ours (colour-science) 380–780 nm at 5 nm too but from a different
// source file: the two differ by up to 0.4 % in these ratios.

#include <array>

namespace phosphor::test {

inline constexpr std::array<double, 5> kLuxpyDerA = {0.310965, 0.806555, 1.017072, 0.573026, 0.495745};
inline constexpr std::array<double, 5> kLuxpyDerF12 = {0.358739, 0.798990, 1.004714, 0.507659, 0.402811};

}  // namespace phosphor::test
