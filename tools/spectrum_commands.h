#pragma once
// `phosphor spectra` and `phosphor info`: what a lighting user asks of the
// built-in data before rendering with it.

#include <string>

namespace phosphor {

// Lists the built-in spectra (optionally one kind) with range and samples.
int listSpectra(const std::string& kind);
// Range, samples, metadata and colorimetry of a built-in name or a CSV file.
int describeSpectrum(const std::string& nameOrFile, const std::string& observer);

}  // namespace phosphor
