#include "spectrum_commands.h"

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <filesystem>
#include <stdexcept>

#include "builtin_catalog.h"
#include "output_paths.h"
#include "core/scene/params/param_set.h"
#include "core/scene/spectrum_value.h"
#include "spectral/atomic_file.h"
#include "spectral/colorimetry.h"
#include "spectral/spectrum_catalog.h"
#include "spectral/spectrum_csv.h"

namespace phosphor {

CLI::App* addSpectraCommand(CLI::App& app, SpectrumCommandOptions& o) {
  CLI::App* c = app.add_subcommand("spectra", "List the built-in spectra and sensors");
  c->add_option("--kind", o.kind, "Only this kind (illuminant, observer, camera, ...)");
  return c;
}

CLI::App* addInfoCommand(CLI::App& app, SpectrumCommandOptions& o) {
  CLI::App* c = app.add_subcommand("info", "Describe a spectrum (range, rows, XYZ, chromaticity) or a luminaire's photometric file (.ies, .ldt: type, symmetry, flux, peak)");
  c->add_option("spectrum", o.spectrum,
                "A built-in name (see 'spectra'), a CSV file, an .ies/.ldt file, or a scene file's spectrum form "
                "as JSON, such as '{\"rgb\": [0.8, 0.1, 0.1]}'")
      ->required();
  c->add_option("--observer", o.observer, "Observer for the colorimetry")->capture_default_str();
  c->add_option("--role", o.role, "What a JSON spectrum form describes (an RGB colour means a different spectrum for each)")
      ->check(CLI::IsMember({"reflectance", "emission"}))
      ->capture_default_str();
  c->add_option("--write-csv", o.writeCsv,
                "Also write the table Phosphor renders with to this spectrum CSV (linear between its rows, zero outside)");
  return c;
}

int listSpectra(const std::string& kind) {
  const SpectrumCatalog& catalog = builtinCatalog();
  fmt::print("{:<28} {:<16} {:>9} {:>9} {:>7}  {}\n", "name", "kind", "from nm", "to nm",
             "rows", "columns");
  int shown = 0;
  for (const CatalogEntry& e : catalog.entries()) {
    if (!kind.empty() && e.kind != kind) continue;
    SpectrumFile file = catalog.loadFile(e);
    const SpectrumTable& t = file.tables.front();
    std::string columns;
    for (const std::string& c : e.columns) columns += (columns.empty() ? "" : ",") + c;
    fmt::print("{:<28} {:<16} {:>9.2f} {:>9.2f} {:>7}  {}\n", e.name, e.kind, t.minLambda(),
               t.maxLambda(), t.size(), columns);
    ++shown;
  }
  if (shown == 0) throw std::runtime_error("no built-in spectra of kind '" + kind + "'");
  return 0;
}

namespace {

// A scene file's SPECTRUM form, resolved exactly as a scene resolves it
// (relative files against the working folder).
SpectrumFile resolveSpectrumForm(const std::string& json, const std::string& role,
                                 std::vector<std::filesystem::path>& filesRead) {
  ParamDocument doc = ParamDocument::parse(json, "the spectrum argument");
  SpectrumResolver resolver(builtinCatalog(), std::filesystem::current_path());
  SpectrumTable t = resolver.resolve(doc.root(), role == "emission" ? SpectrumRole::kEmission
                                                                    : SpectrumRole::kReflectance);
  SpectrumFile file;
  file.path = json;
  file.metadata["name"] = t.name();
  file.metadata["role"] = role;
  file.columns = {"value"};
  file.tables.push_back(std::move(t));
  filesRead = resolver.filesRead();
  return file;
}

// Written through OutputFiles (output_paths.h): never over a file it read.
void writeSpectrumCsv(const std::filesystem::path& path, const SpectrumFile& file,
                      const std::vector<std::filesystem::path>& inputs) {
  OutputFiles outputs;
  outputs.add("--write-csv", path);
  for (const std::filesystem::path& in : inputs) outputs.protect("the spectrum's file", in);
  outputs.check();
  const SpectrumTable& t = file.tables.front();
  std::string text = fmt::format("# name: {}\n# source: phosphor info {}\n", t.name(), file.path);
  text += "wavelength_nm," + file.columns.front() + "\n";
  for (std::size_t i = 0; i < t.size(); ++i)
    text += fmt::format("{:.17g},{:.17g}\n", t.wavelengths()[i], t.values()[i]);  // round-trips exactly
  writeTextAtomically(outputs.stagingPath(path), text);
  outputs.commit();
}

}  // namespace

int describeSpectrum(const SpectrumCommandOptions& options) {
  const SpectrumCatalog& catalog = builtinCatalog();
  const std::string& nameOrFile = options.spectrum;
  bool isForm = !nameOrFile.empty() && (nameOrFile.front() == '{' || nameOrFile.front() == '[');
  // A name with a path or a .csv ending is a file (as in scene files).
  std::error_code ec;  // a symlink loop is the reader's error, not an exception here
  bool isFile = !isForm && (std::filesystem::path(nameOrFile).extension() == ".csv" ||
                            nameOrFile.find('/') != std::string::npos ||
                            std::filesystem::symlink_status(nameOrFile, ec).type() !=
                                std::filesystem::file_type::not_found);
  std::vector<std::filesystem::path> filesRead;
  if (isFile) filesRead.push_back(nameOrFile);
  SpectrumFile file = isForm   ? resolveSpectrumForm(nameOrFile, options.role, filesRead)
                      : isFile ? readSpectrumCsv(nameOrFile)
                               : catalog.loadFile(catalog.require(nameOrFile));
  if (!options.writeCsv.empty()) {
    if (file.tables.size() != 1)
      throw std::runtime_error("--write-csv writes one spectrum, but " + file.path + " has " +
                               std::to_string(file.tables.size()) + " columns");
    writeSpectrumCsv(options.writeCsv, file, filesRead);
  }
  const std::string& observerName = options.observer;
  Sensor observer = catalog.loadSensor(observerName);
  fmt::print("file: {}\n", file.path);
  for (const auto& [key, value] : file.metadata) fmt::print("{}: {}\n", key, value);
  for (std::size_t c = 0; c < file.tables.size(); ++c) {
    const SpectrumTable& t = file.tables[c];
    fmt::print("\ncolumn {}: {} rows, {:.3f} to {:.3f} nm, values {:.6g} to {:.6g}\n",
               file.columns[c], t.size(), t.minLambda(), t.maxLambda(), t.minValue(), t.maxValue());
    double yAbs = absoluteXyz(t, observer).Y;
    if (!(yAbs > 0.0)) {
      fmt::print("  no response under {}\n", observer.name());
      continue;
    }
    Tristimulus xyz = relativeXyz(t, observer);
    Chromaticity xy = chromaticity(xyz);
    fmt::print("  {} XYZ (Y = 100): {:.4f} {:.4f} {:.4f}   x y: {:.5f} {:.5f}\n", observer.name(),
               xyz.X, xyz.Y, xyz.Z, xy.x, xy.y);
    fmt::print("  K_m ∫ S ȳ dλ = {:.6g} (lumens if the table is in W/nm)\n", yAbs);
  }
  return 0;
}

}  // namespace phosphor
