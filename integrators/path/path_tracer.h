#pragma once
// The spectral path tracer: one camera path, n = kLanes wavelengths, next-
// event estimation and BSDF sampling combined by the stochastic balance
// heuristic over every (technique, lane) pair.
//
//   West, Georgiev, Gruson, Hachisuka. Continuous Multiple Importance
//   Sampling. ACM TOG 39(4), 2020 (the SMIS estimator across wavelengths).
//   Wilkie, Nawaz, Droske, Weidlich, Hanika. Hero Wavelength Spectral
//   Sampling. EGSR 2014 (uniform wavelength pdf: the baseline).
//
// It implements DESIGN.md §3:
//
//   ⟨I_c⟩ = Σ_j s_c(λ_j) f(x̄, λ_j) / ( p(λ_j) · Σ_t Σ_k p_t(x̄ | λ_k) )      (3.1)
//
// The wavelength pdf and the sensor enter only through SensorLaneWeights
// (integrators/spectral_estimate.h); trace() returns the per-lane factor
// f(x̄, λ_j) / Σ_{t,k} p_t(x̄ | λ_k) summed over the path's vertices.
// The wavelength sampler is a parameter of the caller, not of this code, so
// hero and continuous MIS run the same tracer.

#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include "core/render/camera.h"
#include "core/render/shared/lane_spectrum.h"
#include "core/render/lights.h"
#include "core/render/sampler.h"
#include "core/render/scene.h"
#include "integrators/path/path_observer.h"
#include "integrators/path/path_settings.h"
#include "spectral/spectrum_table_lanes.h"
#include "spectral/wavelength_distribution.h"

namespace phosphor {

// Each material's reflectance table at the lanes of the tuple a path
// carries, looked up on the first vertex that needs it (a Cornell sample
// visits 6–7 vertices on 3 materials). A new tuple (a path, a fluorescent
// shift, a branch back to the camera's tuple) invalidates every entry.
class TupleReflectances {
 public:
  explicit TupleReflectances(std::size_t materials) : value_(materials), tuple_(materials, 0) {}
  void newTuple() { ++current_; }
  const LaneSpectrum* at(std::size_t material, const SpectrumTable& table, const WavelengthSample& lambda) {
    if (tuple_[material] != current_) {
      evalLanes(table, lambda.lambda, value_[material].v);
      tuple_[material] = current_;
    }
    return &value_[material];
  }

 private:
  std::vector<LaneSpectrum> value_;
  std::vector<std::uint64_t> tuple_;  // the tuple each value was looked up for
  std::uint64_t current_ = 1;
};

// Per-thread scratch, allocated once.
struct PathScratch {
  LanePowers powers;
  // With two or more light groups, R_j of the last path per group (the
  // terms whose light is in group g); empty with one group, which then
  // costs nothing.
  std::vector<LaneSpectrum> groupRadiance;
  TupleReflectances reflectances{0};
  // Each vertex's light sample, overwritten in place (LightSet::sample):
  // kept here so that a path does not zero its 150 bytes first.
  LightSample lightSample;
  // The current pixel's darkness D (roulette_boost.h), set by the caller
  // before each path: the roulette boost is min(D, 8) (1 leaves roulette
  // on the throughput alone) and the first vertex splits into K(D)
  // branches (branchesFor).
  double pixelDarkness = 1.0;
};

struct PathStats {
  std::uint64_t paths = 0, rays = 0, nonFinite = 0;
};

// A path's first vertex given directly instead of found by a ray: a point
// on a surface that is not part of the scene (the virtual receiver of an
// irradiance sensor). The path scatters there by `material` as at a
// surface a camera ray hit, arriving along −wo.
struct SurfaceStart {
  SurfaceHit hit;  // position, normals, positionError (light −1: no emission); material is not read
  const Material* material = nullptr;
  Vec3 wo{0.0f};  // unit: the direction estimated (a sensor: its normal)
};

// Where a path starts: a camera ray (its first vertex is what it hits), or
// a surface point.
using PathStart = std::variant<CameraRay, SurfaceStart>;

class PathTracer {
 public:
  PathTracer(const Scene& scene, const PathSettings& settings);

  PathScratch makeScratch() const {
    const LightSet& lights = scene_.lights();
    return {lights.makeScratch(), std::vector<LaneSpectrum>(lights.groupCount() > 1 ? lights.groupCount() : 0),
            TupleReflectances(scene_.materials().size()), LightSample{}};
  }

  // Returns R_j per lane for one path (never NaN or Inf: a non-finite
  // estimate is counted in stats and returned as zero). From a surface
  // start it is the outgoing radiance along wo, estimated as at any
  // vertex: next-event estimation and BSDF sampling under MIS, every lane.
  // An observer (path reuse) sees the first two vertices and may take the
  // suffix from the second (path_observer.h); the returned value keeps the
  // rest: emission seen directly, next-event estimation at the primary
  // vertex, emission hit at the secondary one.
  LaneSpectrum trace(const PathStart& start, const WavelengthSample& lambda, PixelSampler& sampler,
                     PathScratch& scratch, PathStats& stats, PathObserver* observer = nullptr) const;

 private:
  // The excitation pdf of material i (docs/fluorescence.md §3), or null
  // when it does not fluoresce or can re-emit nothing.
  const WavelengthDistribution* excitationSampler(const Material& material) const;

  const Scene& scene_;
  PathSettings settings_;
  std::vector<std::optional<WavelengthDistribution>> excitation_;  // per scene material
};

}  // namespace phosphor
