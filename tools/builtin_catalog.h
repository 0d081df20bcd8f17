#pragma once
// The built-in spectra (data/spectra/index.csv) of the phosphor program:
// loaded on first use, once per process, where a command first needs them
// (so a bad flag or output is still reported first), and from here passed
// to the scene parser, the Scene and the irradiance measurement, which take
// the catalogue as an argument. A batch renders its jobs in this process;
// they share the one catalogue.

#include "spectral/spectrum_catalog.h"

namespace phosphor {

const SpectrumCatalog& builtinCatalog();

}  // namespace phosphor
