#pragma once
// Linear RGB colour spaces defined by primaries and a white point, and the
// 3×3 matrices between them and CIE XYZ, computed from the chromaticities
// (the construction of SMPTE RP 177, as in IEC 61966-2-1 for sRGB):
//
//   P = [X_r X_g X_b; 1 1 1; Z_r Z_g Z_b],  X = x/y, Z = (1 − x − y)/y,
//   S = P⁻¹ W  (W the white's XYZ with Y = 1),   RGB→XYZ = P · diag(S).
//
// This is for *input* colours (RGB reflectances in scene files). Output
// colour management goes through OpenColorIO.

#include <array>

#include "colorimetry.h"

namespace phosphor {

using Vector3d = std::array<double, 3>;
using Matrix3d = std::array<Vector3d, 3>;  // row-major: m[row][column]

Vector3d multiply(const Matrix3d& m, const Vector3d& v);
Matrix3d multiply(const Matrix3d& a, const Matrix3d& b);
// Throws std::invalid_argument for a singular matrix.
Matrix3d inverse(const Matrix3d& m);

struct RgbPrimaries {
  Chromaticity red, green, blue;
};

// ITU-R BT.709 / sRGB primaries.
inline constexpr RgbPrimaries kRec709Primaries{{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}};

// RGB (1, 1, 1) maps to the white with Y = 1.
Matrix3d rgbToXyzMatrix(const RgbPrimaries& primaries, const Chromaticity& white);
Matrix3d xyzToRgbMatrix(const RgbPrimaries& primaries, const Chromaticity& white);

}  // namespace phosphor
