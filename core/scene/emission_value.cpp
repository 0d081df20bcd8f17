#include "core/scene/emission_value.h"

#include "core/scene/params/param_range.h"
#include "spectral/colorimetry.h"

#include <cstdio>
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

  std::string unit = object.requireOneOf({"flux_lm", "luminance", "intensity_cd", "scale"});
  ParamValue amount = object.require(unit);
  if (unit == "luminance" && kind != EmitterKind::kArea)
    amount.fail("key 'luminance' (cd/m²) is for area lights; " + std::string(lightName) +
                " takes flux_lm, intensity_cd or scale");
  if (unit == "intensity_cd" && kind == EmitterKind::kArea)
    amount.fail("key 'intensity_cd' is for point and spot lights; an area light takes flux_lm, "
                "luminance or scale");
  e.amount = numberIn(amount, kPositive);
  e.amountWhere = {amount.file(), amount.line()};
  e.unit = unit == "flux_lm"        ? EmissionUnit::kLuminousFlux
           : unit == "luminance"    ? EmissionUnit::kLuminance
           : unit == "intensity_cd" ? EmissionUnit::kLuminousIntensity
                                    : EmissionUnit::kRadiometric;
  if (e.unit != EmissionUnit::kRadiometric && !(integrateProduct(e.spectrum, spectra.photopic()) > 0.0))
    spectrum.fail(spectrum.label() + ": '" + e.spectrum.name() +
                  "' has no luminous content (its integral against V(lambda) is 0), so its "
                  "strength cannot be given in photometric units ('" + unit +
                  "'); use 'scale' (radiometric)");

  // Checked here where the geometry does not matter (flux_lm is checked when
  // the scene is built), so that a batch refuses the job before any renders.
  if (e.unit != EmissionUnit::kLuminousFlux) {
    double perTable = e.unit == EmissionUnit::kRadiometric
                          ? e.amount
                          : e.amount / (kKm * integrateProduct(e.spectrum, spectra.photopic()));
    double peak = perTable * e.spectrum.maxValue();
    std::string why = emissionRangeError(unit, e.amount, peak, peak);
    if (!why.empty()) amount.fail(why);
  }

  if (kind == EmitterKind::kArea) {
    e.twoSided = object.getBool("two_sided", false);
  } else if (std::optional<ParamValue> twoSided = object.find("two_sided")) {
    twoSided->fail("key 'two_sided' is for area lights; point and spot lights have no sides");
  }
  object.finish();
  return e;
}

}  // namespace phosphor
