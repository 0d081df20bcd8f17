#include "spectrum_catalog.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "input_error.h"
#include "input_files.h"
#include "text.h"

namespace phosphor {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    std::size_t at = s.find(sep, start);
    out.push_back(s.substr(start, at - start));
    if (at == std::string::npos) return out;
    start = at + 1;
  }
}

// "basis": spectra that are combined linearly, not used alone (srgb-basis,
// the RGB-to-spectrum basis of textures; spectral/srgb_basis.h).
const std::vector<std::string> kKinds = {"illuminant", "observer", "action_spectrum",
                                         "camera", "reflectance", "line_source", "basis"};

}  // namespace

SpectrumCatalog SpectrumCatalog::load(const std::filesystem::path& dataDir) {
  SpectrumCatalog catalog;
  catalog.spectraDir_ = dataDir / "spectra";
  catalog.indexPath_ = (catalog.spectraDir_ / "index.csv").string();
  const std::string& origin = catalog.indexPath_;
  std::istringstream in(readInputFile(catalog.indexPath_, "catalogue index", kMaxCsvBytes));
  std::string line;
  int lineNo = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line.front() == '#') continue;
    if (!header) {
      if (line != "name,file,kind,columns")
        throw InputError(origin, lineNo, "header must be 'name,file,kind,columns'");
      header = true;
      continue;
    }
    std::vector<std::string> cells = split(line, ',');
    if (cells.size() != 4)
      throw InputError(origin, lineNo, "expected 4 columns, found " + std::to_string(cells.size()));
    CatalogEntry e{cells[0], cells[1], cells[2], split(cells[3], ';')};
    if (e.name.empty() || e.file.empty()) throw InputError(origin, lineNo, "empty name or file");
    if (std::find(kKinds.begin(), kKinds.end(), e.kind) == kKinds.end())
      throw InputError(origin, lineNo, "unknown kind '" + e.kind + "'");
    if (catalog.find(e.name))
      throw InputError(origin, lineNo, "name '" + e.name + "' listed twice");
    catalog.entries_.push_back(std::move(e));
  }
  if (catalog.entries_.empty()) throw InputError(origin, 0, "lists no spectra");
  if (catalog.find("V")) catalog.photopic_ = catalog.loadSpectrum("V");
  return catalog;
}

const CatalogEntry* SpectrumCatalog::find(std::string_view name) const {
  std::string key = lowercase(name);
  for (const CatalogEntry& e : entries_)
    if (lowercase(e.name) == key) return &e;
  return nullptr;
}

const CatalogEntry& SpectrumCatalog::require(std::string_view name) const {
  if (const CatalogEntry* e = find(name)) return *e;
  // Suggest names sharing the first two characters, the common typo case.
  std::string key = lowercase(name).substr(0, 2);
  std::vector<std::string> similar;
  for (const CatalogEntry& e : entries_)
    if (lowercase(e.name).substr(0, 2) == key) similar.push_back(e.name);
  throw InputError(indexPath_, 0,
                   "no built-in spectrum named '" + std::string(name) + "'" +
                       (similar.empty() ? " (run 'phosphor spectra' for the list)"
                                        : " (similar: " + joinNames(similar) + ")"));
}

SpectrumFile SpectrumCatalog::loadFile(const CatalogEntry& e) const {
  SpectrumFile file = readSpectrumCsv(path(e));
  if (file.columns != e.columns)
    throw InputError(file.path, 0, "columns differ from those listed in " + indexPath_);
  return file;
}

SpectrumTable SpectrumCatalog::loadSpectrum(std::string_view name) const {
  const CatalogEntry& e = require(name);
  SpectrumFile file = loadFile(e);
  if (file.tables.size() != 1)
    throw InputError(file.path, 0,
                     "built-in '" + e.name + "' has " + std::to_string(file.tables.size()) +
                         " columns; a single spectrum is expected here (it is a sensor)");
  return std::move(file.tables.front());
}

const SpectrumTable& SpectrumCatalog::photopic() const {
  if (!photopic_) require("V");  // the error naming the index
  return *photopic_;
}

Sensor SpectrumCatalog::loadSensor(std::string_view name) const {
  const CatalogEntry& e = require(name);
  if (e.kind != "observer" && e.kind != "action_spectrum" && e.kind != "camera")
    throw InputError(indexPath_, 0, "built-in '" + e.name + "' is a " + e.kind + ", not a sensor");
  SpectrumFile file = loadFile(e);
  std::vector<std::string> names = file.columns;
  if (names == std::vector<std::string>{"x_bar", "y_bar", "z_bar"}) names = {"X", "Y", "Z"};
  Sensor sensor = makeSensor(e.name, names, std::move(file.tables));
  // Photometric scaling (CIE 015:2018 §6): K_m for the photopic observers,
  // K'_m for the scotopic V'. Other sensors stay radiometric.
  if (e.name == "V'") sensor.setUnits(1700.06, "cd/m^2 (scotopic luminance, K'm = 1700.06 lm/W)");
  else if (e.kind == "observer")
    sensor.setUnits(683.002, "cd/m^2 (Y is luminance; X, Z on the same scale; Km = 683.002 lm/W)");
  return sensor;
}

}  // namespace phosphor
