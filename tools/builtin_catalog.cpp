#include "builtin_catalog.h"

#include "spectral/data_directory.h"

namespace phosphor {

const SpectrumCatalog& builtinCatalog() {
  static const SpectrumCatalog catalog = SpectrumCatalog::load(dataDirectory());
  return catalog;
}

}  // namespace phosphor
