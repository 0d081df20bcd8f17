#pragma once
// RGB to spectrum for input colours, after W. Jakob and J. Hanika, "A
// Low-Dimensional Function Space for Efficient Spectral Upsampling",
// Computer Graphics Forum 38(2), 2019.
//
// A reflectance is the sigmoid of a quadratic polynomial:
//
//   s(λ) = ½ + x / (2 √(1 + x²)),   x = c0 λ² + c1 λ + c2,
//
// smooth and strictly inside (0, 1) by construction. Where the paper
// precomputes a table of coefficients, Phosphor fits each colour when the
// scene is read: a damped Gauss-Newton (Levenberg-Marquardt) solve of the
// three equations rgb(s) = target, walked out from the grey of the same mean
// so that saturated colours start from a nearby solution (as the paper,
// building its table, starts each colour from a solved neighbour). The fit runs on the normalised wavelength
// t = (λ − 360)/470 for conditioning; the coefficients are reported in λ.
//
// rgb(s) is the colour of the reflectance tabulated at 1 nm over 360–830 nm
// (the table the renderer receives, linear between nodes) under the
// illuminant with the observer (here D65 and CIE 1931 2°), XYZ normalised so
// that the perfect white has Y = 1, then converted to linear Rec.709 by the
// matrix computed from the primaries and the illuminant's own chromaticity.
// The integrals are the exact ones of spectrum_integral.h, so the fitted
// table round-trips through colorimetry.h to the solver's tolerance.

#include <optional>
#include <vector>

#include "rgb_color_space.h"
#include "sensor.h"
#include "spectrum_table.h"

namespace phosphor {

struct SigmoidPolynomial {
  double c0 = 0.0, c1 = 0.0, c2 = 0.0;  // λ in nm
  double eval(double lambdaNm) const;
};

struct RgbFit {
  SigmoidPolynomial polynomial;
  SpectrumTable reflectance;  // s tabulated at 1 nm, 360–830 nm
  double residual = 0.0;      // max_i |rgb_i(reflectance) − target_i|
};

class RgbUpsampler {
 public:
  static constexpr double kStart = 360.0, kEnd = 830.0;  // nm, 1 nm nodes

  // `illuminant` is the white point's SPD (D65), `observer` a three-channel
  // sensor (CIE 1931 2°). Throws std::invalid_argument if the illuminant
  // has no luminance.
  RgbUpsampler(const SpectrumTable& illuminant, const Sensor& observer,
               const RgbPrimaries& primaries = kRec709Primaries);

  // The reflectance whose colour is `rgb`, each component in [0, 1].
  // (0,0,0) and (1,1,1), the sigmoid's limits, give the constant tables 0
  // and 1 exactly; greys give a constant sigmoid. Returns nullopt when the
  // solver cannot reach `rgb` to within `tolerance` (outside the set of
  // colours a smooth bounded reflectance has). Throws std::invalid_argument
  // for a component outside [0, 1] or not finite.
  std::optional<RgbFit> fitReflectance(const Vector3d& rgb, double tolerance = 1e-9) const;

  // Linear RGB of the reflectance table under the illuminant (white = 1).
  Vector3d rgbOfReflectance(const SpectrumTable& reflectance) const;

  const Matrix3d& xyzToRgb() const { return xyzToRgb_; }
  const Chromaticity& white() const { return white_; }
  const SpectrumTable& illuminant() const { return illuminant_; }

 private:
  struct Coefficients { double a = 0, b = 0, c = 0; };  // in t
  Vector3d forward(const Coefficients& k) const;
  bool solve(Coefficients& k, const Vector3d& target, double tolerance) const;

  SpectrumTable illuminant_;
  Sensor observer_;
  Chromaticity white_;
  Matrix3d xyzToRgb_{};
  // rgb(s) = Σ_i weights_[i] s(λ_i) exactly, for s linear between the 1 nm
  // nodes λ_i: the hat function of node i integrated against illuminant ×
  // observer, normalised and converted to RGB.
  std::vector<Vector3d> weights_;
};

}  // namespace phosphor
