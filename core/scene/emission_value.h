#pragma once
// An EMISSION value of a scene file (docs/scene-format.md, "Emission"):
//
//   {"spectrum": SPECTRUM, "flux_lm": 1700}         total luminous flux
//   {"spectrum": SPECTRUM, "luminance": 1000}       cd/m², area lights only
//   {"spectrum": SPECTRUM, "intensity_cd": 100}     point and spot lights only
//   {"spectrum": SPECTRUM, "scale": 1.0}            radiometric: the table times scale
//   + "two_sided": false                            area lights only
//   + "group": "desk"                               the light group (README "Light groups")
//
//   {"spectrum": SPECTRUM, "photometry": "downlight.ies"}   a measured luminaire: on
//     + "flux_lm": 1200 or "multiplier": 0.8 (optional)     point and spot lights, or
//                                                           a rectangle or disk (its opening)
//
// Exactly one of the four amounts, or with "photometry" at most flux_lm or
// multiplier (the file's candela times 1 by default). The renderer scales the SPD to meet it
// (core/render/scene.h emissionScale); here, and only here, it is validated:
// the amount positive, the spectrum not zero, the unit one the light can
// have, and for photometric units a spectrum with luminous content
// (∫ S V dλ > 0).

#include "core/scene/params/param_set.h"
#include "core/scene/scene_description.h"
#include "core/scene/spectrum_value.h"

namespace phosphor {

enum class EmitterKind { kArea, kPoint, kSpot };

// A light group name: 1 to 32 of [A-Za-z0-9_-], so that it can stand in
// EXR channel names (group.<name>.R) and command-line weights (name=0.5).
bool isLightGroupName(const std::string& name);

EmissionDesc parseEmission(const ParamValue& value, EmitterKind kind,
                           const SpectrumResolver& spectra);

// The renderer carries emission, powers and pixels in floats. With a scaled
// SPD's peak (per nm) and a camera exposure inside these ranges, a pixel
// (at most 683 lm/W x 470 nm x peak x exposure, with headroom for
// interreflection) neither overflows nor flushes to zero.
inline constexpr double kLargestEmissionPeak = 1e20, kSmallestEmissionPeak = 1e-20;
inline constexpr double kLargestExposure = 1e12, kSmallestExposure = 1e-12;
// Empty when `peak` (and `power`, the peak times the light's power factor)
// is in range; else the message for key `key` given as `amount`.
std::string emissionRangeError(const std::string& key, double amount, double peak, double power);

}  // namespace phosphor
