#pragma once
// The linear RGB-to-spectrum basis of textures (data/spectra/srgb_basis.csv,
// built-in 'srgb-basis'; after C. Mallett and C. Yuksel, "Spectral Primary
// Decomposition for Rendering with sRGB Reflectance", EGSR 2019; computed
// by tools/make_srgb_basis.py, see data/spectra/PROVENANCE.md):
//
//   ρ(λ) = r b_r(λ) + g b_g(λ) + b b_b(λ)
//
// for a linear Rec.709 colour (r, g, b) in [0, 1]³. Each b_k is
// non-negative, b_r + b_g + b_b = 1 on 360–830 nm, and b_k under D65 with
// the CIE 1931 observer is the primary e_k; so ρ ∈ [0, 1], white is 1, and
// (the map being linear) a filtered texel's spectrum is the filtered spectra.
//
// Like every table: linear between the rows, zero outside them.

#include <array>
#include <vector>

#include "rgb_color_space.h"
#include "spectrum_catalog.h"
#include "spectrum_table.h"

namespace phosphor {

class SrgbBasis {
 public:
  // The columns r, g, b of one file. Throws std::invalid_argument unless
  // there are exactly three columns on the same uniformly spaced
  // wavelengths, every value is in [0, 1] and every row sums to 1 (to 1e-9).
  explicit SrgbBasis(const SpectrumFile& file);
  // The built-in 'srgb-basis'.
  static SrgbBasis load(const SpectrumCatalog& catalog);

  // (b_r(λ), b_g(λ), b_b(λ)): one interval lookup for the three columns.
  Vector3d eval(double lambda) const;
  // r b_r(λ) + g b_g(λ) + b b_b(λ).
  double reflectance(const Vector3d& rgb, double lambda) const {
    Vector3d b = eval(lambda);
    return rgb[0] * b[0] + rgb[1] * b[1] + rgb[2] * b[2];
  }

  // Column k (0 = r, 1 = g, 2 = b) as a table, for integrals.
  const SpectrumTable& column(int k) const { return columns_[static_cast<std::size_t>(k)]; }

 private:
  std::array<SpectrumTable, 3> columns_;
  double start_ = 0.0, step_ = 1.0, inverseStep_ = 1.0;
  std::vector<Vector3d> rows_;  // the three columns, interleaved
};

}  // namespace phosphor
