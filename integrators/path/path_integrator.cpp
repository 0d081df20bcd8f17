#include "path_integrator.h"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <memory>

#include "core/render/embree_scene.h"
#include "integrators/path/path_tracer.h"
#include "integrators/render_passes.h"
#include "integrators/spectral_estimate.h"

namespace phosphor {
namespace {

constexpr int kTileSize = 16;

struct ThreadState {
  PathScratch scratch;
  PathStats stats;
  std::unique_ptr<SensorLaneWeights> weights = std::make_unique<SensorLaneWeights>();  // 16 KB: off the stack
};

}  // namespace

RenderOutcome renderPathTraced(const Scene& scene, const WavelengthDistribution& wavelengths,
                               const PathRenderOptions& options) {
  // Plain ints, not a structured binding: clang 14 (the fuzz build) cannot
  // capture bindings in the lambdas below.
  const PixelWindow window = pixelWindow(scene.cameraDesc());
  const int x0 = window.x0, y0 = window.y0, x1 = window.x1, y1 = window.y1;
  RenderOutcome outcome = startingOutcome(scene, options.resume);

  PathTracer tracer(scene, options.path);
  tbb::enumerable_thread_specific<ThreadState> threads([&] { return ThreadState{tracer.makeScratch(), {}}; });
  int tilesX = (x1 - x0 + kTileSize - 1) / kTileSize, tilesY = (y1 - y0 + kTileSize - 1) / kTileSize;
  int tiles = tilesX * tilesY;
  const std::uint64_t pixelsPerPass = std::uint64_t(x1 - x0) * (y1 - y0);
  std::atomic<bool>& interrupt = interruptRequested();
  Film& film = outcome.film;

  runPasses(options.budget, options.showProgress, pixelsPerPass, outcome, [&](int pass) {
    const auto sample = static_cast<std::uint32_t>(options.budget.firstSample + std::uint32_t(pass));
    std::atomic<int> finished{0};
    tbb::parallel_for(tbb::blocked_range<int>(0, tiles, 1), [&](const tbb::blocked_range<int>& range) {
      enableFlushToZero();
      ThreadState& ts = threads.local();
      PixelSampler sampler(options.seed);
      double values[kMaxSensorChannels];
      for (int tile = range.begin(); tile != range.end(); ++tile) {
        if (interrupt.load(std::memory_order_relaxed)) return;
        int tx = x0 + (tile % tilesX) * kTileSize, ty = y0 + (tile / tilesX) * kTileSize;
        for (int y = ty; y < std::min(ty + kTileSize, y1); ++y)
          for (int x = tx; x < std::min(tx + kTileSize, x1); ++x) {
            if (alreadySampled(film, options.resume, options.resumeBase, x, y, sample)) continue;
            sampler.start(x, y, sample);
            Vec2 pixel = sampler.next2D();
            Vec2 lens = sampler.next2D();
            WavelengthSample lambda = wavelengths.sampleTuple(sampler.next1D());
            CameraRay ray = scene.camera().generateRay(x + pixel.x, y + pixel.y, lens);
            LaneSpectrum r = tracer.trace(ray, lambda, sampler, ts.scratch, ts.stats);
            ts.weights->set(scene.sensor(), lambda, options.exposure);
            ts.weights->apply(r, values);
            film.add(x, y, values);
          }
        finished.fetch_add(1, std::memory_order_relaxed);
      }
    });
    return finished.load() == tiles;
  });
  collectStats(threads, outcome);
  return outcome;
}

}  // namespace phosphor
