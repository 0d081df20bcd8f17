#include "integrators/job/render_job.h"

#include "integrators/irradiance/irradiance_measurement.h"
#include "integrators/reuse/reuse_integrator.h"
#include "integrators/wavelength_samplers.h"

namespace phosphor {

RenderOutcome renderScene(const Scene& scene, const RenderJob& job) {
  const RenderSettings& s = job.settings;
  WavelengthDistribution wavelengths = makeWavelengthSampler(s.wavelengths, scene.sensor(), scene.lights(), s.cmisEpsilon,
                                                             scene.materials());
  PathRenderOptions options;
  options.path = pathSettingsOf(s);
  options.budget = job.budget;
  options.resume = job.resume;
  options.resumeBase = job.resumeBase;
  options.seed = s.seed;
  options.exposure = scene.cameraDesc().exposure;
  options.showProgress = job.showProgress;
  switch (s.integrator) {
    case IntegratorKind::kReuse:
      return renderWithReuse(scene, wavelengths, options, ReuseSettings{s.reuseBlock});
    case IntegratorKind::kPath:
      break;
  }
  return renderPathTraced(scene, wavelengths, options);
}

IrradianceResults measureSensors(const Scene& scene, const SceneDescription& desc, const SpectrumCatalog& catalog,
                                 const RenderSettings& settings, int spp, std::uint32_t firstSample, int batches) {
  IrradianceOptions options;
  options.path = pathSettingsOf(settings);
  options.wavelengths = settings.wavelengths;
  options.cmisEpsilon = settings.cmisEpsilon;
  options.seed = settings.seed;
  options.sppOverride = spp;
  options.firstSample = firstSample;
  options.batches = batches;
  return measureIrradiance(scene, desc, catalog, options);
}

}  // namespace phosphor
