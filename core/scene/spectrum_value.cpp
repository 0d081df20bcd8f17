#include "core/scene/spectrum_value.h"

#include <algorithm>

#include "core/scene/params/name_suggestions.h"
#include "core/scene/params/param_range.h"
#include "spectral/blackbody.h"
#include "spectral/input_error.h"
#include "spectral/spectrum_csv.h"
#include "spectral/table_rules.h"
#include "spectral/text.h"

namespace phosphor {
namespace {

bool endsWithCsv(const std::string& s) {
  return s.size() >= 4 && lowercase(s.substr(s.size() - 4)) == ".csv";
}

SpectrumTable renamed(const SpectrumTable& t, std::vector<double> values, std::string name) {
  return SpectrumTable(std::vector<double>(t.wavelengths().begin(), t.wavelengths().end()),
                       std::move(values), std::move(name));
}

}  // namespace

SpectrumResolver::SpectrumResolver(const SpectrumCatalog& catalog, std::filesystem::path baseDir)
    : catalog_(catalog), baseDir_(std::move(baseDir)) {}

std::filesystem::path SpectrumResolver::resolvePath(const std::string& relative) const {
  std::filesystem::path p(relative);
  if (p.is_absolute()) return p.lexically_normal();
  return (std::filesystem::absolute(baseDir_) / p).lexically_normal();
}

const SpectrumTable& SpectrumResolver::photopic() const { return catalog_.photopic(); }

const RgbUpsampler& SpectrumResolver::upsampler() const {
  if (!upsampler_) upsampler_.emplace(catalog_.loadSpectrum("D65"), catalog_.loadSensor("CIE1931-2"));
  return *upsampler_;
}

const SrgbBasis& SpectrumResolver::srgbBasis() const {
  if (!srgbBasis_) srgbBasis_.emplace(SrgbBasis::load(catalog_));
  return *srgbBasis_;
}

SpectrumTable SpectrumResolver::resolve(const ParamValue& value, SpectrumRole role) const {
  SpectrumTable table = resolveUnchecked(value, role);
  if (role == SpectrumRole::kReflectance && table.maxValue() > 1.0) {
    auto peak = std::max_element(table.values().begin(), table.values().end());
    double lambda = table.wavelengths()[peak - table.values().begin()];
    value.fail(value.label() + ": a reflectance cannot exceed 1, but '" + table.name() +
               "' reaches " + formatNumber(*peak) + " at " + formatNumber(lambda) + " nm");
  }
  if (role == SpectrumRole::kOpticalConstant &&
      (table.minLambda() > kVisibleStart || table.maxLambda() < kVisibleEnd))
    value.fail(value.label() + ": '" + table.name() + "' covers " + formatNumber(table.minLambda()) +
               "-" + formatNumber(table.maxLambda()) +
               " nm, but an optical constant must cover 360-830 nm (a table is zero outside "
               "its rows; extend it with explicit rows)");
  return table;
}

SpectrumTable SpectrumResolver::resolveUnchecked(const ParamValue& value, SpectrumRole role) const {
  if (value.isNumber()) {
    double v = numberIn(value, kNonNegative);
    return SpectrumTable::constant(v, kVisibleStart, kVisibleEnd, "constant " + formatNumber(v));
  }
  if (value.isString()) {
    const std::string& s = value.asString();
    return endsWithCsv(s) ? csvFile(value, s, std::nullopt) : builtIn(value);
  }
  if (value.isArray()) return inlineTable(value);
  if (!value.isObject())
    value.failKind(
        "a spectrum (a built-in name, a .csv file, a number, [[nm, value], ...] or an object)");

  ParamSet object = value.asObject();
  std::string form = object.requireOneOf({"file", "blackbody", "rgb", "spectrum"});
  SpectrumTable table;
  if (form == "file") {
    std::optional<ParamValue> column = object.find("column");
    table = csvFile(object.require("file"), object.require("file").asString(),
                    column ? std::optional<std::string>(column->asString()) : std::nullopt);
  } else if (form == "blackbody") {
    table = blackbodySpectrum(numberIn(object.require("blackbody"), kPositive));
  } else if (form == "rgb") {
    table = fromRgb(object.require("rgb"), role);
  } else {
    SpectrumTable inner = resolveUnchecked(object.require("spectrum"), role);
    double scale = numberIn(object.require("scale"), kNonNegative);
    std::vector<double> values(inner.values().begin(), inner.values().end());
    for (double& v : values) v *= scale;
    table = renamed(inner, std::move(values), inner.name() + " x " + formatNumber(scale));
  }
  object.finish();
  return table;
}

SpectrumTable SpectrumResolver::builtIn(const ParamValue& value) const {
  const std::string& name = value.asString();
  const CatalogEntry* entry = catalog_.find(name);
  if (!entry) {
    std::vector<std::string> names;
    for (const CatalogEntry& e : catalog_.entries()) names.push_back(e.name);
    std::vector<std::string> similar = similarNames(name, names);
    value.fail(value.label() + ": unknown built-in spectrum '" + name + "'" +
               (similar.empty() ? "" : " (similar: " + joinNames(similar) + ")") +
               "; 'phosphor spectra' lists the built-ins, and a file name must end in .csv");
  }
  if (entry->columns.size() != 1)
    value.fail(value.label() + ": built-in '" + entry->name + "' (" + entry->kind + ") has " +
               std::to_string(entry->columns.size()) +
               " channels; a single spectrum is expected here");
  try {
    SpectrumFile file = catalog_.loadFile(*entry);
    SpectrumTable& t = file.tables.front();
    return renamed(t, std::vector<double>(t.values().begin(), t.values().end()), entry->name);
  } catch (const InputError& e) {
    value.fail(value.label() + ": " + e.what());
  }
}

SpectrumTable SpectrumResolver::csvFile(const ParamValue& where, const std::string& file,
                                        const std::optional<std::string>& column) const {
  SpectrumFile f;
  try {
    std::filesystem::path path = resolvePath(file);
    f = readSpectrumCsv(path);
    if (std::find(filesRead_.begin(), filesRead_.end(), path) == filesRead_.end()) filesRead_.push_back(path);
  } catch (const InputError& e) {
    where.fail(where.label() + ": " + e.what());
  }
  if (column) {
    try {
      return f.column(*column);
    } catch (const InputError& e) {
      where.fail(where.label() + ": " + e.what());
    }
  }
  if (f.tables.size() != 1)
    where.fail(where.label() + ": '" + file + "' has " + std::to_string(f.tables.size()) +
               " value columns (" + joinNames(f.columns) +
               "); choose one with {\"file\": \"" + file + "\", \"column\": \"...\"}");
  return f.tables.front();
}

SpectrumTable SpectrumResolver::inlineTable(const ParamValue& value) const {
  std::size_t n = value.size();
  if (n < 2)
    value.fail(value.label() + ": an inline spectrum needs at least two rows [nm, value], found " +
               std::to_string(n));
  std::vector<double> lambda, values;
  for (std::size_t i = 0; i < n; ++i) {
    ParamValue row = value.at(i);
    std::vector<double> cells = row.asNumbers(2);
    std::optional<double> previous;
    if (!lambda.empty()) previous = lambda.back();
    if (std::string why = wavelengthProblem(cells[0], formatNumber(cells[0]), previous); !why.empty())
      row.fail(row.label() + ": " + why);
    if (std::string why = valueProblem(cells[1], formatNumber(cells[1]), false); !why.empty())
      row.fail(row.label() + ": " + why);
    lambda.push_back(cells[0]);
    values.push_back(cells[1]);
  }
  return SpectrumTable(std::move(lambda), std::move(values),
                       "inline table (line " + std::to_string(value.line()) + ")");
}

SpectrumTable SpectrumResolver::fromRgb(const ParamValue& value, SpectrumRole role) const {
  std::vector<double> c = value.asNumbers(3);
  for (std::size_t i = 0; i < 3; ++i) {
    if (role == SpectrumRole::kReflectance)
      numberIn(value.at(i), closedInterval(0.0, 1.0));
    else
      numberIn(value.at(i), kNonNegative);
  }
  std::string name = "rgb(" + formatNumber(c[0]) + ", " + formatNumber(c[1]) + ", " + formatNumber(c[2]) + ")";
  // Colours brighter than white (emission, optical constants) are fitted at
  // rgb / max and scaled back: the fit is linear in that factor.
  double scale = std::max({c[0], c[1], c[2], 1.0});
  Vector3d target{c[0] / scale, c[1] / scale, c[2] / scale};
  std::optional<RgbFit> fit = upsampler().fitReflectance(target);
  if (!fit)
    value.fail(value.label() + ": " + name +
               " cannot be matched by a smooth reflectance under D65");
  const SpectrumTable& s = fit->reflectance;
  std::vector<double> lambda, values;
  const SpectrumTable& d65 = upsampler().illuminant();
  double d65At560 = d65.eval(560.0);
  for (double l = kVisibleStart; l <= kVisibleEnd; l += 1.0) {
    lambda.push_back(l);
    double v = s.eval(l) * scale;
    if (role == SpectrumRole::kEmission) v *= d65.eval(l) / d65At560;
    values.push_back(v);
  }
  if (role == SpectrumRole::kEmission) name += " x D65";
  return SpectrumTable(std::move(lambda), std::move(values), name);
}

}  // namespace phosphor
