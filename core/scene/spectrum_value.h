#pragma once
// A SPECTRUM value of a scene file (docs/scene-format.md, "Spectra"), resolved
// to a table:
//
//   "FL11"                          a built-in (SpectrumCatalog, any case)
//   "lamp.csv"                      a CSV file, relative to the scene's folder
//   {"file": "cmf.csv", "column": "y_bar"}
//   [[400, 0.1], [700, 0.9]]        an inline table, validated like a CSV
//   0.5                             a constant over 360–830 nm
//   {"blackbody": 2700}             Planck, 0.5 nm over 360–830 nm, peak 1
//   {"rgb": [0.8, 0.1, 0.1]}        Jakob-Hanika upsampling (rgb_upsampling.h)
//   {"spectrum": SPECTRUM, "scale": 2}
//
// Every problem is an InputError at the scene line of the value (or of the
// offending row); errors inside a CSV file keep their own file:line after
// the scene's.

#include <filesystem>
#include <optional>
#include <string>

#include "core/scene/params/param_set.h"
#include "spectral/rgb_upsampling.h"
#include "spectral/spectrum_catalog.h"
#include "spectral/srgb_basis.h"
#include "spectral/spectrum_table.h"

namespace phosphor {

// What a spectrum describes decides its checks and what an RGB colour means.
enum class SpectrumRole {
  // A diffuse reflectance: every value in [0, 1]; RGB components in [0, 1],
  // upsampled to a sigmoid that stays inside (0, 1).
  kReflectance,
  // An emission SPD: non-negative. RGB components ≥ 0 give D65 × the sigmoid
  // fitted to rgb / max(rgb), times max(rgb): a light of that colour.
  kEmission,
  // A measured optical constant (conductor η and k, a refractive index
  // table): non-negative and covering 360–830 nm, since a table is zero
  // outside its range. RGB gives the sigmoid of rgb / max(rgb) × max(rgb).
  kOpticalConstant,
};

// The visible range every generated spectrum spans.
inline constexpr double kVisibleStart = 360.0, kVisibleEnd = 830.0;

class SpectrumResolver {
 public:
  // Relative file names resolve against `baseDir`.
  SpectrumResolver(const SpectrumCatalog& catalog, std::filesystem::path baseDir);

  SpectrumTable resolve(const ParamValue& value, SpectrumRole role) const;

  // `relative` against the base folder, made absolute and normal.
  std::filesystem::path resolvePath(const std::string& relative) const;

  const SpectrumCatalog& catalog() const { return catalog_; }
  // The CSV files read so far (absolute), each once.
  const std::vector<std::filesystem::path>& filesRead() const { return filesRead_; }
  // V(λ), for the luminous content of lights (loaded on first use).
  const SpectrumTable& photopic() const;
  // D65 with the CIE 1931 observer (built on first use).
  const RgbUpsampler& upsampler() const;
  // The texture basis, built-in 'srgb-basis' (loaded on first use).
  const SrgbBasis& srgbBasis() const;

 private:
  SpectrumTable resolveUnchecked(const ParamValue& value, SpectrumRole role) const;
  SpectrumTable builtIn(const ParamValue& value) const;
  SpectrumTable csvFile(const ParamValue& where, const std::string& file,
                        const std::optional<std::string>& column) const;
  SpectrumTable inlineTable(const ParamValue& value) const;
  SpectrumTable fromRgb(const ParamValue& value, SpectrumRole role) const;

  const SpectrumCatalog& catalog_;
  std::filesystem::path baseDir_;
  mutable std::optional<RgbUpsampler> upsampler_;
  mutable std::optional<SrgbBasis> srgbBasis_;
  mutable std::vector<std::filesystem::path> filesRead_;
};

}  // namespace phosphor
