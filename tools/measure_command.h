#pragma once
// `phosphor measure SCENE -o OUT.json`: the scene's irradiance sensors
// (lighting studies) without an image. Writes OUT.json (every reading and
// the grids' summaries), OUT.csv (a row per sensor point) and, per grid,
// OUT-<grid>.png (illuminance in false colour), and prints the summaries.
// The outputs are checked before the scene is measured (output_paths.h:
// none may be the scene or a file it reads, such as a spectrum CSV named
// like OUT.csv) and replaced together once all are written.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/scene/scene_description.h"
#include "integrators/irradiance/irradiance_measurement.h"
#include "integrators/irradiance/irradiance_results.h"
#include "output_paths.h"
#include "settings_flags.h"

namespace phosphor {

struct MeasureCommandOptions {
  std::string scene, output;
  std::string sceneBaseDir;  // relative paths in the scene resolve here (default: its folder)
  std::string outputRoot;    // when set, every output must lie under this folder (batch jobs)
  SampleFlags samples;           // --spp per point (default: the scene's sensors.spp), --first-sample, --threads
  int batches = kDefaultSensorBatches;  // --batches: independent randomisations for the standard errors
  RenderSettingsFlags settings;  // the scene's render settings overridden (not --integrator: points are path traced)
  bool quiet = false;
};

// `phosphor measure` and its options, added to `app`.
CLI::App* addMeasureCommand(CLI::App& app, MeasureCommandOptions& options);

// The checks of the options that touch no file (ranges, -o's extension).
void checkMeasureFlags(const MeasureCommandOptions& options);
int runMeasure(const MeasureCommandOptions& options);

// The reports for `output` (a .json path): the JSON, OUT.csv beside it and
// OUT-<grid>.png per grid (the grid's name made a safe file name,
// output_paths.h), added to `files` to be checked before any work.
void addIrradianceReports(OutputFiles& files, const std::string& output, const std::vector<std::string>& grids);
// Writes them (to their staging paths in `files`; the caller commits) and
// prints the grid summaries unless quiet. Shared with `merge`.
void writeIrradianceReports(const OutputFiles& files, const std::string& output, const IrradianceResults& results,
                            bool quiet);

}  // namespace phosphor
