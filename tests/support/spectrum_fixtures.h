#pragma once
// Spectral inputs shared by the material tests: tables, a glass IOR and
// wavelength tuples. Header-only; no test logic.

#include <cmath>
#include <vector>

#include "core/scene/scene_description.h"
#include "spectral/spectrum_table.h"
#include "spectral/wavelength_distribution.h"

namespace phosphor::test {

inline SpectrumTable flatSpectrum(double value) {
  return SpectrumTable::constant(value, 300.0, 900.0, "flat");
}
// Linear from `at360` at 360 nm to `at830` at 830 nm (so lanes differ).
inline SpectrumTable rampSpectrum(double at360, double at830) {
  return SpectrumTable({360.0, 830.0}, {at360, at830}, "ramp");
}

// Schott N-BK7 Sellmeier coefficients (λ in µm, C in µm²).
inline SellmeierIor bk7Sellmeier() {
  return {{1.03961212, 0.231792344, 1.01046945}, {0.00600069867, 0.0200179144, 103.560653}};
}

// A Gaussian band tabulated every `step` nm over centre ± halfWidth,
// symmetric about its centre (fluorescence emission).
inline SpectrumTable gaussianBand(double centre, double sigma, double halfWidth, double step) {
  std::vector<double> x, v;
  int n = static_cast<int>(std::lround(2.0 * halfWidth / step));
  for (int i = 0; i <= n; ++i) {
    double l = centre - halfWidth + step * i;
    x.push_back(l);
    v.push_back(std::exp(-0.5 * (l - centre) * (l - centre) / (sigma * sigma)));
  }
  return SpectrumTable(x, v, "gaussian band");
}

// ∫_lo^hi f by the midpoint rule on `cells` cells: converges as 1/cells²
// and knows nothing of where a table's rows are (independent of the
// exact integrals it checks).
template <class F>
double midpointIntegral(F f, double lo, double hi, int cells) {
  double h = (hi - lo) / cells, sum = 0.0;
  for (int i = 0; i < cells; ++i) sum += f(lo + (i + 0.5) * h);
  return sum * h;
}

inline WavelengthSample lanes(double l0, double l1, double l2, double l3) {
  WavelengthSample s;
  s.lambda = {l0, l1, l2, l3};
  s.pdf.fill(1.0 / 470.0);
  return s;
}
inline WavelengthSample defaultLanes() { return lanes(450.0, 567.5, 685.0, 802.5); }

// The tuple rotated so that lane j becomes the hero.
inline WavelengthSample withHero(const WavelengthSample& s, int j) {
  WavelengthSample r;
  for (int k = 0; k < kLanes; ++k) {
    r.lambda[k] = s.lambda[(j + k) % kLanes];
    r.pdf[k] = s.pdf[(j + k) % kLanes];
  }
  return r;
}

}  // namespace phosphor::test
