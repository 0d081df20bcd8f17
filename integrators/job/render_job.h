#pragma once
// The render library's entry points: a built scene and its typed settings
// in, a film (or the sensors' readings) and statistics out. The commands
// (tools/) parse options, check and write files; everything between them
// is here, so `render`, `measure`, `batch` and the tests run one code path,
// and each integrator's settings come from RenderSettings in one place.

#include <cstdint>

#include "core/render/scene.h"
#include "core/scene/render_settings.h"
#include "integrators/irradiance/irradiance_measurement.h"
#include "integrators/path/path_integrator.h"

namespace phosphor {

struct RenderJob {
  RenderSettings settings;  // the scene's, with the command line's overrides
  RenderBudget budget;      // samples (settings.spp unless the caller chose), time, first sample
  // Resuming (PathRenderOptions): the film to continue and the sample
  // index of its pixels' first samples.
  const Film* resume = nullptr;
  std::uint32_t resumeBase = 0;
  bool showProgress = false;
};

// Builds the wavelength sampler the settings name (for the scene's sensor
// and lamps) and runs the integrator they name; the camera's exposure is
// the scene's.
RenderOutcome renderScene(const Scene& scene, const RenderJob& job);

// The scene's irradiance sensors under the same settings: depth,
// dispersion, technique, seed, wavelength sampler and its ε. A sensor point
// is path traced whatever settings.integrator says: path reuse shares
// vertices between neighbouring pixels, and a point has none. `spp` 0
// takes the scene's sensors.spp; `batches` are the independent
// randomisations the standard errors come from (irradiance_measurement.h).
IrradianceResults measureSensors(const Scene& scene, const SceneDescription& desc, const SpectrumCatalog& catalog,
                                 const RenderSettings& settings, int spp = 0, std::uint32_t firstSample = 0,
                                 int batches = kDefaultSensorBatches);

}  // namespace phosphor
