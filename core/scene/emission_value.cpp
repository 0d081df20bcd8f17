#include "core/scene/emission_value.h"

#include <cctype>
#include <cstdio>
#include <system_error>

#include "core/scene/params/param_range.h"
#include "spectral/colorimetry.h"
#include "spectral/input_error.h"
#include "spectral/input_files.h"
#include "spectral/photometry/photometric_file.h"
#include "spectral/spectrum_integral.h"

namespace phosphor {

std::string emissionRangeError(const std::string& key, double amount, double peak, double power) {
  if (peak <= kLargestEmissionPeak && power <= kLargestEmissionPeak && peak >= kSmallestEmissionPeak) return "";
  char text[200];
  std::snprintf(text, sizeof text,
                "key '%s': %.4g gives an emission peak of %.4g per nm, outside the %.0e to %.0e that the "
                "renderer's floats hold",
                key.c_str(), amount, peak, kSmallestEmissionPeak, kLargestEmissionPeak);
  return text;
}

namespace {
// A name as a one-line message can show it: control bytes as \xNN.
std::string shownName(const std::string& name) {
  std::string out;
  for (char c : name) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(c));
      out += hex;
    } else {
      out += c;
    }
  }
  return out;
}

// The "photometry" key: an IES or EULUMDAT file, read strictly (its own
// errors name the file and line; a missing one is blamed on the key).
PhotometryDesc readPhotometry(const ParamValue& file, const SpectrumResolver& spectra) {
  std::filesystem::path path = spectra.resolvePath(file.asString());
  if (!isPhotometricFileName(path))
    file.fail(file.label() + ": '" + file.asString() +
              "' is not a photometric file (expected .ies, IES LM-63, or .ldt, EULUMDAT)");
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    file.fail(file.label() + ": photometric file '" + file.asString() + "' not found (looked for " +
              path.string() + ")");
  try {
    requireInputFile(path, "photometric file", kMaxPhotometryBytes);
  } catch (const InputError& e) {
    file.fail(file.label() + ": " + e.what());
  }
  PhotometricFile read = readPhotometricFile(path);
  if (!(read.table.luminousFlux() > 0.0))
    file.fail(file.label() + ": '" + file.asString() + "' has no intensity in any direction (its candela table is all 0)");
  return {path, std::make_shared<const PhotometricTable>(std::move(read.table))};
}

}  // namespace

bool isLightGroupName(const std::string& name) {
  if (name.empty() || name.size() > 32) return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
  return true;
}

EmissionDesc parseEmission(const ParamValue& value, EmitterKind kind,
                           const SpectrumResolver& spectra) {
  if (!value.isObject())
    value.failKind("an emission object {\"spectrum\": ..., \"flux_lm\" | \"luminance\" | "
                   "\"intensity_cd\" | \"scale\": ...}");
  ParamSet object = value.asObject();
  const char* lightName = kind == EmitterKind::kArea ? "an area light" : "a point or spot light";
  EmissionDesc e;

  ParamValue spectrum = object.require("spectrum");
  e.spectrum = spectra.resolve(spectrum, SpectrumRole::kEmission);
  if (!(e.spectrum.maxValue() > 0.0))
    spectrum.fail(spectrum.label() + ": '" + e.spectrum.name() + "' is zero everywhere; a light must emit");

  std::optional<ParamValue> photometry = object.find("photometry");
  std::string unit;
  if (photometry) {
    for (const char* other : {"luminance", "intensity_cd", "scale"})
      if (std::optional<ParamValue> v = object.find(other))
        v->fail(std::string("key '") + other + "' does not go with 'photometry': the file gives the intensity "
                "in candela; rescale it by 'flux_lm' (the total) or 'multiplier'");
    e.photometry = readPhotometry(*photometry, spectra);
    unit = object.findOneOf({"flux_lm", "multiplier"}).value_or("");
  } else {
    if (std::optional<ParamValue> m = object.find("multiplier"))
      m->fail("key 'multiplier' scales a photometric file's candela; this light has no 'photometry'");
    unit = object.requireOneOf({"flux_lm", "luminance", "intensity_cd", "scale"});
  }
  // A photometric file on its own is its candela times 1; the error of any
  // amount is blamed on the key that gave it.
  ParamValue amount = unit.empty() ? *photometry : object.require(unit);
  if (unit == "luminance" && kind != EmitterKind::kArea)
    amount.fail("key 'luminance' (cd/m²) is for area lights; " + std::string(lightName) +
                " takes flux_lm, intensity_cd or scale");
  if (unit == "intensity_cd" && kind == EmitterKind::kArea)
    amount.fail("key 'intensity_cd' is for point and spot lights; an area light takes flux_lm, "
                "luminance or scale");
  e.amount = unit.empty() ? 1.0 : numberIn(amount, kPositive);
  e.amountWhere = {amount.file(), amount.line()};
  e.unit = unit == "flux_lm"        ? EmissionUnit::kLuminousFlux
           : unit == "luminance"    ? EmissionUnit::kLuminance
           : unit == "intensity_cd" ? EmissionUnit::kLuminousIntensity
           : unit == "scale"        ? EmissionUnit::kRadiometric
                                    : EmissionUnit::kMultiplier;
  if (unit.empty()) unit = "multiplier";
  if (e.unit != EmissionUnit::kRadiometric && !(integrateProduct(e.spectrum, spectra.photopic()) > 0.0))
    spectrum.fail(spectrum.label() + ": '" + e.spectrum.name() +
                  "' has no luminous content (its integral against V(lambda) is 0), so its "
                  "strength cannot be given in photometric units" +
                  (e.photometry ? std::string(" (a photometric file is in candela)")
                                : " ('" + unit + "'); use 'scale' (radiometric)"));

  // Checked here where the geometry does not matter (flux_lm is checked when
  // the scene is built), so that a batch refuses the job before any renders.
  if (e.unit != EmissionUnit::kLuminousFlux) {
    double perTable = e.unit == EmissionUnit::kRadiometric
                          ? e.amount
                          : e.amount / (kKm * integrateProduct(e.spectrum, spectra.photopic()));
    double peak = perTable * e.spectrum.maxValue() * (e.photometry ? e.photometry->table->peak().candela : 1.0);
    std::string why = emissionRangeError(unit, e.amount, peak, peak);
    if (!why.empty()) amount.fail(why);
  }

  if (kind == EmitterKind::kArea && e.photometry) {
    if (std::optional<ParamValue> twoSided = object.find("two_sided"))
      twoSided->fail("key 'two_sided' does not go with 'photometry': a luminous opening emits the file's "
                     "intensity from its front face");
  } else if (kind == EmitterKind::kArea) {
    e.twoSided = object.getBool("two_sided", false);
  } else if (std::optional<ParamValue> twoSided = object.find("two_sided")) {
    twoSided->fail("key 'two_sided' is for area lights; point and spot lights have no sides");
  }
  if (std::optional<ParamValue> group = object.find("group")) {
    if (!group->isString()) group->failKind("a light group name (a string)");
    e.group = group->asString();
    if (!isLightGroupName(e.group))
      group->fail(group->label() + ": '" + shownName(e.group) +
                  "' is not a light group name: 1 to 32 letters, digits, '_' or '-' (it names EXR channels)");
  }
  object.finish();
  return e;
}

}  // namespace phosphor
