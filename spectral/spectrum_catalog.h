#pragma once
// The built-in spectra: data/spectra/index.csv lists every table shipped in
// data/spectra/ (name, file, kind, value columns). Names are matched without
// regard to case ("fl11" finds FL11). Observers, action spectra and cameras
// double as built-in sensors, one channel per value column.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sensor.h"
#include "spectrum_csv.h"
#include "spectrum_table.h"

namespace phosphor {

struct CatalogEntry {
  std::string name;
  std::string file;                  // relative to data/spectra/
  std::string kind;                  // illuminant, observer, action_spectrum, camera, ...
  std::vector<std::string> columns;  // value columns
};

class SpectrumCatalog {
 public:
  // Reads <dataDir>/spectra/index.csv; InputError names file and line.
  static SpectrumCatalog load(const std::filesystem::path& dataDir);

  const std::vector<CatalogEntry>& entries() const { return entries_; }
  const CatalogEntry* find(std::string_view name) const;
  // As find, but an InputError listing similar names when nothing matches.
  const CatalogEntry& require(std::string_view name) const;
  std::filesystem::path path(const CatalogEntry& e) const { return spectraDir_ / e.file; }

  SpectrumFile loadFile(const CatalogEntry& e) const;
  // A single-column built-in (an illuminant, V(λ), a line source).
  SpectrumTable loadSpectrum(std::string_view name) const;
  // An observer, action-spectrum set or camera as a sensor. The CIE
  // observers' channels are named X, Y, Z.
  Sensor loadSensor(std::string_view name) const;

  // V(λ), which every scene with a photometric quantity (lux, lumens, nits)
  // needs: read once with the catalog, not once per use. An InputError when
  // the catalog has no "V".
  const SpectrumTable& photopic() const;

 private:
  std::filesystem::path spectraDir_;
  std::string indexPath_;
  std::vector<CatalogEntry> entries_;
  std::optional<SpectrumTable> photopic_;  // when the index has "V"
};

}  // namespace phosphor
