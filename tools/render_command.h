#pragma once
// `phosphor render SCENE -o OUT.exr [...]`: scene file to EXR.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "settings_flags.h"

namespace phosphor {

struct RenderCommandOptions {
  std::string scene;
  std::string sceneBaseDir;  // relative paths in the scene resolve here (default: its folder)
  std::string output;
  std::string outputRoot;    // when set, every output must lie under this folder (batch jobs)
  SampleFlags samples;               // --spp (default: the scene's), --first-sample, --threads
  std::optional<double> seconds;     // --time
  RenderSettingsFlags settings;      // the scene's render settings overridden
  std::vector<int> resolution;  // empty, or width and height
  std::string preview;             // PNG beside the EXR (or -o itself ends in .png)
  std::optional<std::string> ocioConfig, display, view, colorspace;
  std::optional<double> exposure;  // stops; none: automatic
  std::string falsecolor;          // false-colour luminance PNG
  std::string falsecolorRange;     // LO:HI cd/m², empty: from the image
  std::string falsecolorMap = "turbo";
  std::string compression = "zip";
  bool half = false;
  std::optional<int> spectralBins;  // none: no spectral channels
  std::string spectralRange = "360:830";
  bool quiet = false;
  bool resume = false;  // continue the render in `output` to the sample budget
};

// `phosphor render` and its options, added to `app`.
CLI::App* addRenderCommand(CLI::App& app, RenderCommandOptions& options);

// The checks of the options that touch no file: ranges (the scene's own,
// core/scene/setting_ranges.h) and the outputs' extensions. runRender does them
// first; throws std::runtime_error.
void checkRenderFlags(const RenderCommandOptions& options);

// Every output is checked before the render (output_paths.h) and replaced
// only once all are written. Returns the process exit code: 0, or 130
// after an interrupt (the finished passes written; with none, nothing).
int runRender(const RenderCommandOptions& options);

}  // namespace phosphor
