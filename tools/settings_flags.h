#pragma once
// The flags that override the scene's render settings, declared once for
// the commands that render (render, measure; batch sets the scene's keys
// instead) and checked by the scene's own rules: the ranges of
// core/scene/setting_ranges.h and the names of core/scene/render_settings.h,
// so a value the scene refuses the command line refuses, in the same words.


#include <cstdint>
#include <optional>
#include <string>

#include "core/scene/render_settings.h"

// CLI11 is header-only and costs seconds per file: only the .cpp files that
// declare options include it.
namespace CLI {
class App;
}  // namespace CLI

namespace phosphor {

// None: the scene's value.
struct RenderSettingsFlags {
  std::optional<std::uint32_t> seed;
  std::optional<int> maxDepth;
  std::optional<int> branches;
  std::optional<WavelengthSampling> wavelengths;
  std::optional<double> cmisEpsilon;
  std::optional<DispersionMode> dispersion;
  std::optional<Technique> technique;
  std::optional<IntegratorKind> integrator;  // images only
  std::optional<int> reuseBlock;             // images only
};

// What the flags are for: an image takes every flag; sensors take all but
// --integrator and --reuse-block (a sensor point is path traced).
enum class SettingsFlagsFor { kImage, kSensors };

void addRenderSettingsFlags(CLI::App& command, RenderSettingsFlags& flags, SettingsFlagsFor use);

// Throws std::runtime_error "--max-depth must be at least 1, found 0".
void checkRenderSettingsFlags(const RenderSettingsFlags& flags);

// The scene's settings with the given flags in place of its values.
RenderSettings withFlags(RenderSettings settings, const RenderSettingsFlags& flags);

// How many samples, from which index, on how many threads: the same three
// flags for an image (per pixel) and for sensors (per point).
struct SampleFlags {
  std::optional<int> spp;
  std::optional<std::uint32_t> firstSample;  // a part of a split run (phosphor merge); given or not
  std::optional<int> threads;
};

// `sppHelp` says what a sample is per and where the default comes from.
void addSampleFlags(CLI::App& command, SampleFlags& flags, const std::string& sppHelp);
// Throws std::runtime_error "--spp must be at least 1, found 0".
void checkSampleFlags(const SampleFlags& flags);

}  // namespace phosphor
