#pragma once
// `phosphor spectra` and `phosphor info`: what a lighting user asks of the
// built-in data before rendering with it.


#include <string>

// CLI11 is header-only and costs seconds per file: only the .cpp files that
// declare options include it.
namespace CLI {
class App;
}  // namespace CLI

namespace phosphor {

struct SpectrumCommandOptions {
  std::string kind;                    // spectra --kind
  std::string spectrum;                // info SPECTRUM
  std::string observer = "CIE1931-2";  // info --observer
  std::string role = "reflectance";    // info --role, for a JSON spectrum form
  std::string writeCsv;                // info --write-csv
};

// `phosphor spectra` and `phosphor info`, added to `app`.
CLI::App* addSpectraCommand(CLI::App& app, SpectrumCommandOptions& options);
CLI::App* addInfoCommand(CLI::App& app, SpectrumCommandOptions& options);

// Lists the built-in spectra (optionally one kind) with range and samples.
int listSpectra(const std::string& kind);
// Range, samples, metadata and colorimetry of a built-in name, a CSV file, or
// any SPECTRUM form of a scene file given as JSON ('{"rgb": [0.8, 0.1, 0.1]}',
// '{"blackbody": 3000}'), resolved as the renderer resolves it for `role`;
// with writeCsv, that table also goes to a spectrum CSV (one column).
int describeSpectrum(const SpectrumCommandOptions& options);

}  // namespace phosphor
