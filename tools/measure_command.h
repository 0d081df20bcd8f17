#pragma once
// `phosphor measure SCENE -o OUT.json`: the scene's irradiance sensors
// (lighting studies) without an image. Writes OUT.json (every reading and
// the grids' summaries), OUT.csv (a row per sensor point) and, per grid,
// OUT-<grid>.png (illuminance in false colour), and prints the summaries.

#include <cstdint>
#include <optional>
#include <string>

#include "core/scene_description.h"
#include "integrators/irradiance/irradiance_results.h"

namespace phosphor {

struct MeasureCommandOptions {
  std::string scene, output;
  std::string sceneBaseDir;  // relative paths in the scene resolve here (default: its folder)
  std::optional<int> spp, threads, maxDepth;
  std::uint32_t firstSample = 0;
  std::optional<std::uint32_t> seed;
  std::optional<std::string> wavelengths;
  std::optional<std::string> technique;  // diagnostic: mis (default), bsdf or nee
  bool quiet = false;
};

int runMeasure(const MeasureCommandOptions& options);

// Writes the three kinds of report for `output` (a .json path) and prints
// the grid summaries unless quiet; shared with `render` for scenes with
// sensors.
void writeIrradianceReports(const std::string& output, const IrradianceResults& results, bool quiet);

}  // namespace phosphor
