#pragma once
// Measures the scene's irradiance sensors (core/scene/irradiance_sensors.h) with
// the spectral path tracer: at each point, a virtual white Lambertian
// receiver facing along the normal has outgoing radiance L_o = E / π, so π
// times the path tracer's estimate of L_o (next-event estimation and BSDF
// sampling under MIS, every lane) estimates the spectral irradiance E.
//
// The wavelength sampler is the one the camera uses, built for the
// lighting sensor (V(λ), the α-opic set and any bins) and the scene's
// lamps. Each point's samples run in order on one thread, so results are
// bit-identical for any thread count.
//
// Standard errors from independent randomisations. The samples are
// stratified quasi-random points, so the i.i.d. formula (sample standard
// deviation over √n) overstates their error, by 10 to 600 times in our
// scenes. Instead sample s belongs to batch b = s mod B and is sample
// s div B of that batch's own randomisation: PixelSampler(seed) at
// (i, kSensorRow, s div B) in batch b, kSensorRow being a pixel row no
// camera uses. The B batch means are independent and identically
// distributed, and the standard error is theirs
// (meanAndErrorFromBatches). The batch of a sample depends only on its
// index, so parts of a run split by sample range (--first-sample) add up
// to the same batches and merge to the unsplit result. spp must be a
// multiple of B, so that every batch has the same number of samples.

#include <string>

#include "core/render/scene.h"
#include "integrators/irradiance/irradiance_results.h"
#include "integrators/path/path_settings.h"

namespace phosphor {

inline constexpr int kDefaultSensorBatches = 16;

struct IrradianceOptions {
  PathSettings path;
  WavelengthSampling wavelengths = WavelengthSampling::kCmis;
  double cmisEpsilon = kDefaultCmisEpsilon;
  std::uint32_t seed = 0;
  int sppOverride = 0;  // 0: the scene's sensors.spp
  std::uint32_t firstSample = 0;  // samples firstSample … firstSample + spp − 1 (a part of a split run)
  int batches = kDefaultSensorBatches;  // independent randomisations, at least 2; spp is a multiple of it
};

// Throws std::runtime_error when `spp` samples do not split into `batches`
// equal batches (or batches < 2), saying which sample counts would.
void checkSensorBatches(int spp, int batches);

// Throws std::runtime_error when the scene has no sensors, or for
// checkSensorBatches. The lighting
// sensor (V(λ), the α-opic action spectra) and D65 come from `catalog`.
IrradianceResults measureIrradiance(const Scene& scene, const SceneDescription& desc,
                                    const SpectrumCatalog& catalog, const IrradianceOptions& options);

}  // namespace phosphor
