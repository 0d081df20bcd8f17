#pragma once
// Colour difference for comparing renders: CIE 1976 L*a*b* from XYZ against
// a white (CIE 15:2004, §8.2.1), and the CIEDE2000 difference (CIE 142-2001;
// the formulas as written out by Sharma, Wu and Dalal, Color Res. Appl.
// 30(1), 2005, whose test pairs the unit test reproduces). OpenColorIO has
// no Lab or ΔE, so these few closed forms are written here.

namespace phosphor {

struct Lab {
  double L, a, b;
};

// XYZ and the white on the same scale (for absolute renders: cd/m²).
Lab labFromXyz(double X, double Y, double Z, double whiteX, double whiteY, double whiteZ);

double ciede2000(const Lab& reference, const Lab& sample);

}  // namespace phosphor
