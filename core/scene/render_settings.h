#pragma once
// The render settings, typed: read once from the scene's "render" block
// (scene_parser.cpp) and once from the command line (tools/settings_flags.h),
// both against the ranges of setting_ranges.h and the names below, and
// converted once to each integrator's settings (integrators/job/render_job.h).
// Nothing downstream parses a setting's name again.

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace phosphor {

enum class IntegratorKind { kPath, kReuse };

enum class WavelengthSampling {
  kHero,     // uniform on the sensor's range (Wilkie et al. 2014), the baseline
  kVisible,  // scene independent, ∝ 1/cosh² around 538 nm
  kCmis      // ∝ the scene's lamps × the sensor, with a defensive share (West et al. 2020)
};

enum class DispersionMode {
  kMis,                // every lane stays alive and MIS weights them (DESIGN.md §3)
  kTerminateSecondary  // the mainstream choice: the hero carries on alone
};

// Which techniques close a path at a vertex. Only `kMis` is a renderer; the
// other two are diagnostics that must converge to the same image (the
// validation suite's estimator-consistency test): a visibility or MIS-weight
// fault in one technique shows up as a difference.
enum class Technique {
  kMis,   // light sampling and BSDF sampling, balance heuristic over both and every lane
  kBsdf,  // BSDF sampling alone; point and spot lights, which it cannot hit, by light sampling
  kNee    // light sampling alone; emission seen directly or through a delta bounce by BSDF sampling
};

// Measured with tools/measure_cmis_epsilon.sh (README, "Choosing ε"): on
// the shipped peaky scenes ε = 0.05 costs 0.2–6 % relative MSE against
// ε = 0, and ε = 1 (sensor only) is 2–160× worse; 0.05 keeps a real
// defensive share at that small price.
inline constexpr double kDefaultCmisEpsilon = 0.05;

// Measured (docs/performance.md, "Splitting at the first vertex"): on the Cornell boxes
// 2 branches cost 0.81–0.85 of the unsplit relMSE·t and 3 cost 0.82–0.91;
// 2 is as good or better everywhere, and keeps a pass shorter.
inline constexpr int kDefaultBranches = 2;

struct RenderSettings {
  int spp = 64;       // the image's samples per pixel (sensors have their own, sensors.spp)
  int maxDepth = 16;  // scattering events: 1 = direct lighting
  std::uint32_t seed = 0;
  IntegratorKind integrator = IntegratorKind::kPath;
  int reuseBlock = 3;  // pixels per side of a path-reuse block
  int branches = kDefaultBranches;  // continuations per first vertex of a path; 1 does not split
  WavelengthSampling wavelengths = WavelengthSampling::kCmis;
  double cmisEpsilon = kDefaultCmisEpsilon;  // the cmis pdf's defensive share
  DispersionMode dispersion = DispersionMode::kMis;
  Technique technique = Technique::kMis;  // command line only: a diagnostic
};

// ---- Names, one table per setting: the scene's words and the flags' ------

template <class E>
struct NamedChoice {
  const char* name;
  E value;
};

inline constexpr NamedChoice<IntegratorKind> kIntegratorNames[] = {{"path", IntegratorKind::kPath},
                                                                   {"reuse", IntegratorKind::kReuse}};
inline constexpr NamedChoice<WavelengthSampling> kWavelengthSamplingNames[] = {
    {"hero", WavelengthSampling::kHero}, {"visible", WavelengthSampling::kVisible}, {"cmis", WavelengthSampling::kCmis}};
inline constexpr NamedChoice<DispersionMode> kDispersionNames[] = {{"mis", DispersionMode::kMis},
                                                                   {"terminate", DispersionMode::kTerminateSecondary}};
inline constexpr NamedChoice<Technique> kTechniqueNames[] = {
    {"mis", Technique::kMis}, {"bsdf", Technique::kBsdf}, {"nee", Technique::kNee}};

// The table of an enum, found by its type.
constexpr std::span<const NamedChoice<IntegratorKind>> choicesOf(IntegratorKind) { return kIntegratorNames; }
constexpr std::span<const NamedChoice<WavelengthSampling>> choicesOf(WavelengthSampling) {
  return kWavelengthSamplingNames;
}
constexpr std::span<const NamedChoice<DispersionMode>> choicesOf(DispersionMode) { return kDispersionNames; }
constexpr std::span<const NamedChoice<Technique>> choicesOf(Technique) { return kTechniqueNames; }

template <class E>
const char* nameOf(E value) {
  for (const NamedChoice<E>& c : choicesOf(value))
    if (c.value == value) return c.name;
  return "?";  // not reached: every enumerator has a name
}

template <class E>
std::optional<E> fromName(std::string_view name) {
  for (const NamedChoice<E>& c : choicesOf(E{}))
    if (name == c.name) return c.value;
  return std::nullopt;
}

template <class E>
std::vector<std::string_view> namesOf() {
  std::vector<std::string_view> names;
  for (const NamedChoice<E>& c : choicesOf(E{})) names.push_back(c.name);
  return names;
}

}  // namespace phosphor
