#include "photometry_info.h"

#include <fmt/core.h>

#include "spectral/photometry/photometric_file.h"

namespace phosphor {
namespace {

const char* frameOf(PhotometricType type) {
  switch (type) {
    case PhotometricType::C: return "C (gamma from nadir = -z, C0 plane along +x, C90 along +y)";
    case PhotometricType::B: return "B (polar axis y; V about y from the beam axis +x, H towards +y)";
    case PhotometricType::A: return "A (polar axis z; H about z from the beam axis +x, V elevation)";
  }
  return "?";
}

}  // namespace

int describePhotometry(const std::string& path) {
  PhotometricFile file = readPhotometricFile(path);
  const PhotometricTable& t = file.table;
  bool typeC = t.type == PhotometricType::C;
  fmt::print("file: {}\n", file.path);
  fmt::print("format: {}\n", file.format);
  for (const auto& [key, value] : file.keywords)
    if (!value.empty()) fmt::print("  {}{}{}\n", key, key.empty() ? "" : ": ", value);
  fmt::print("photometric type: {}\n", frameOf(t.type));
  fmt::print("symmetry: {}\n", photometricSymmetryName(t.symmetry));
  fmt::print("angles in the file: {} {}, {} {} ({} to {} degrees)\n", file.horizontalAnglesInFile,
             typeC ? "C-planes" : "horizontal", file.verticalAnglesInFile, typeC ? "gamma" : "vertical",
             t.verticalDeg.front(), t.verticalDeg.back());
  fmt::print("table after symmetry: {} x {} ({} to {} degrees horizontally)\n", t.horizontalDeg.size(),
             t.verticalDeg.size(), t.horizontalDeg.front(), t.horizontalDeg.back());
  double flux = t.luminousFlux();
  if (file.ratedLumens)
    fmt::print("rated lumens: {:.6g} lm ({} lamp{})\n", *file.ratedLumens, file.lamps, file.lamps == 1 ? "" : "s");
  else
    fmt::print("rated lumens: none (absolute photometry)\n");
  fmt::print("integrated flux: {:.6g} lm (exact integral of the bilinear interpolant)\n", flux);
  if (file.ratedLumens)
    fmt::print("ratio (LOR, flux / rated): {:.4g} ({:.4g} %)\n", flux / *file.ratedLumens,
               100.0 * flux / *file.ratedLumens);
  else
    fmt::print("ratio (LOR): none (absolute photometry: the table is the luminaire's own output)\n");
  PhotometricTable::Peak p = t.peak();
  fmt::print("peak intensity: {:.6g} cd at {} {}, {} {}\n", p.candela, typeC ? "C" : "H", p.horizontalDeg,
             typeC ? "gamma" : "V", p.verticalDeg);
  fmt::print("luminous opening: width {:.4g} m, length {:.4g} m, height {:.4g} m\n", file.openingWidthM,
             file.openingLengthM, file.openingHeightM);
  fmt::print("ballast factor: {:.4g} (not applied), input power: {:.4g} W\n", file.ballastFactor, file.inputWatts);
  return 0;
}

}  // namespace phosphor
