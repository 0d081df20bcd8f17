#include "settings_flags.h"

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

#include "command_limits.h"
#include "core/scene/setting_ranges.h"
#include "spectral/text.h"

namespace phosphor {
namespace {

// A flag that takes one of a setting's names (render_settings.h): CLI11
// reads the enumerator's number, so the name is mapped to it first.
template <class E>
CLI::Option* addChoiceFlag(CLI::App& command, const std::string& name, std::optional<E>& value,
                           const std::string& help) {
  const std::string names = joinNames(namesOf<E>());
  return command.add_option(name, value, help + ": " + names)
      ->type_name("NAME")
      ->transform(CLI::Validator(
          [names](std::string& text) -> std::string {
            std::optional<E> e = fromName<E>(text);
            if (!e) return text + ": expected one of " + names;
            text = std::to_string(static_cast<int>(*e));
            return "";
          },
          "", "choice"));
}

}  // namespace

void addRenderSettingsFlags(CLI::App& command, RenderSettingsFlags& f, SettingsFlagsFor use) {
  command.add_option("--seed", f.seed, "Seed of the sampler (default: the scene's render.seed)");
  command.add_option("--max-depth", f.maxDepth, "Maximum number of scattering events (default: render.max_depth)");
  command.add_option("--branches", f.branches,
                     "Continuations per first vertex of a path, 1 to 16; 1 does not split; dark pixels take up to 4 times as many (default: render.branches, 2)");
  addChoiceFlag(command, "--wavelengths", f.wavelengths, "Wavelength sampler (default: render.wavelengths)");
  command.add_option("--cmis-epsilon", f.cmisEpsilon, "Defensive fraction of the cmis pdf (default: render.cmis_epsilon, 0.05)");
  addChoiceFlag(command, "--dispersion", f.dispersion, "Dispersive lanes (default: render.dispersion)");
  addChoiceFlag(command, "--technique", f.technique,
                "Closing techniques, a diagnostic (default mis; one alone: the same result, more noise)");
  if (use == SettingsFlagsFor::kSensors) return;
  addChoiceFlag(command, "--integrator", f.integrator, "Integrator (default: render.integrator)");
  command.add_option("--reuse-block", f.reuseBlock, "Pixels per side of a path-reuse block, 1 to 8 (default: render.reuse_block)");
}

void checkRenderSettingsFlags(const RenderSettingsFlags& f) {
  if (f.maxDepth) checkFlagRange("--max-depth", *f.maxDepth, kMaxDepthRange);
  if (f.branches) checkFlagRange("--branches", *f.branches, kBranchesRange);
  if (f.reuseBlock) checkFlagRange("--reuse-block", *f.reuseBlock, kReuseBlockRange);
  if (f.cmisEpsilon) checkFlagRange("--cmis-epsilon", *f.cmisEpsilon, kCmisEpsilonRange);
  // --seed: CLI11 takes an unsigned 32-bit number only, kSeedRange.
}

RenderSettings withFlags(RenderSettings s, const RenderSettingsFlags& f) {
  if (f.seed) s.seed = *f.seed;
  if (f.maxDepth) s.maxDepth = *f.maxDepth;
  if (f.branches) s.branches = *f.branches;
  if (f.wavelengths) s.wavelengths = *f.wavelengths;
  if (f.cmisEpsilon) s.cmisEpsilon = *f.cmisEpsilon;
  if (f.dispersion) s.dispersion = *f.dispersion;
  if (f.technique) s.technique = *f.technique;
  if (f.integrator) s.integrator = *f.integrator;
  if (f.reuseBlock) s.reuseBlock = *f.reuseBlock;
  return s;
}

void addSampleFlags(CLI::App& command, SampleFlags& f, const std::string& sppHelp) {
  command.add_option("--spp", f.spp, sppHelp);
  command.add_option("--first-sample", f.firstSample,
                     "Index of the first sample, for a part of a split run (see merge)");
  command.add_option("--threads", f.threads, "Worker threads (default: all cores)");
}

void checkSampleFlags(const SampleFlags& f) {
  if (f.spp) checkFlagRange("--spp", *f.spp, kSppRange);
  if (f.threads && *f.threads < 1) throw std::runtime_error("--threads must be at least 1");
}

}  // namespace phosphor
