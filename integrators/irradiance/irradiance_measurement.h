#pragma once
// Measures the scene's irradiance sensors (core/scene/irradiance_sensors.h) with
// the spectral path tracer: at each point, a virtual white Lambertian
// receiver facing along the normal has outgoing radiance L_o = E / π, so π
// times the path tracer's estimate of L_o (next-event estimation and BSDF
// sampling under MIS, every lane) estimates the spectral irradiance E.
//
// The wavelength sampler is the one the camera uses, built for the
// lighting sensor (V(λ), the α-opic set and any bins) and the scene's
// lamps. Sample s of point i draws from PixelSampler(seed) at
// (i, kSensorRow, s): a pixel row no camera uses, so sensor and image
// samples never coincide. Each point's samples run in order on one thread,
// so results are bit-identical for any thread count, and the standard
// error is the sample standard deviation over √n.

#include <string>

#include "core/render/scene.h"
#include "integrators/irradiance/irradiance_results.h"
#include "integrators/path/path_settings.h"

namespace phosphor {

struct IrradianceOptions {
  PathSettings path;
  WavelengthSampling wavelengths = WavelengthSampling::kCmis;
  double cmisEpsilon = kDefaultCmisEpsilon;
  std::uint32_t seed = 0;
  int sppOverride = 0;  // 0: the scene's sensors.spp
  std::uint32_t firstSample = 0;  // samples firstSample … firstSample + spp − 1 (a part of a split run)
};

// Throws std::runtime_error when the scene has no sensors. The lighting
// sensor (V(λ), the α-opic action spectra) and D65 come from `catalog`.
IrradianceResults measureIrradiance(const Scene& scene, const SceneDescription& desc,
                                    const SpectrumCatalog& catalog, const IrradianceOptions& options);

}  // namespace phosphor
