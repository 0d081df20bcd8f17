#pragma once
// The built-in catalogue (data/spectra/index.csv), loaded once per test
// process, for the tests that parse scenes, build a Scene or measure: the
// parser, the Scene and the measurement take the catalogue as an argument.

#include "spectral/data_directory.h"
#include "spectral/spectrum_catalog.h"

namespace phosphor::test {

inline const SpectrumCatalog& builtinCatalog() {
  static const SpectrumCatalog c = SpectrumCatalog::load(dataDirectory());
  return c;
}

}  // namespace phosphor::test
