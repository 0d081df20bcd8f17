#pragma once
// What a worker thread keeps to trace paths and turn their lanes into
// sensor channels: one per thread (tbb::enumerable_thread_specific, see
// integrators/tile_loop.h), made before the first sample, so that the hot
// path allocates nothing. Integrators that keep more derive from it.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/render/sampler.h"
#include "integrators/path/path_tracer.h"
#include "integrators/spectral_estimate.h"

namespace phosphor {

struct PathThread {
  PathThread(const PathTracer& tracer, std::uint32_t seed)
      : scratch(tracer.makeScratch()), sampler(seed),
        values(kMaxSensorChannels * (1 + scratch.groupRadiance.size())) {}

  PathScratch scratch;
  PathStats stats;     // summed by collectStats (render_passes.h)
  PixelSampler sampler;  // start() sets all of its state but the seed
  std::unique_ptr<SensorLaneWeights> weights = std::make_unique<SensorLaneWeights>();  // 16 KB: off the stack
  // One sample's channel values, for the film: the sensor's, then each
  // light group's (integrators/light_group_channels.h).
  std::vector<double> values;
};

}  // namespace phosphor
