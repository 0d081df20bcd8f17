#include "reuse_integrator.h"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <memory>
#include <stdexcept>

#include "core/render/embree_scene.h"
#include "integrators/path/path_tracer.h"
#include "integrators/render_passes.h"
#include "integrators/reuse/reuse_block.h"
#include "integrators/spectral_estimate.h"

namespace phosphor {
namespace {

constexpr int kWorkPixels = 16;  // a work item covers about 16 × 16 pixels

struct ThreadState {
  PathScratch scratch;
  PathStats stats;
  std::unique_ptr<SensorLaneWeights> weights = std::make_unique<SensorLaneWeights>();
  std::unique_ptr<ReuseBlockScratch> block = std::make_unique<ReuseBlockScratch>();
  std::array<ReuseVertices, kMaxReuseBlockPixels> vertices;
  std::array<LaneSpectrum, kMaxReuseBlockPixels> radiance;
  std::array<int, 2 * kMaxReuseBlockPixels> pixel;  // x, y of each block pixel
};

}  // namespace

RenderOutcome renderWithReuse(const Scene& scene, const WavelengthDistribution& wavelengths,
                              const PathRenderOptions& options, const ReuseSettings& reuse) {
  const int b = reuse.block;
  if (b < 1 || b * b > kMaxReuseBlockPixels)
    throw std::runtime_error("the reuse block must be 1 to 8 pixels wide, got " + std::to_string(b));
  if (options.path.russianRouletteDepth < 2)
    throw std::logic_error("reuse needs the first bounce free of Russian roulette");
  // Plain ints, not a structured binding: clang 14 (the fuzz build) cannot
  // capture bindings in the lambdas below.
  const PixelWindow window = pixelWindow(scene.cameraDesc());
  const int x0 = window.x0, y0 = window.y0, x1 = window.x1, y1 = window.y1;
  RenderOutcome outcome = startingOutcome(scene, options.resume);

  PathTracer tracer(scene, options.path);
  ReuseBlock gatherer(scene);
  tbb::enumerable_thread_specific<ThreadState> threads([&] {
    ThreadState t;
    t.scratch = tracer.makeScratch();
    return t;
  });
  std::atomic<bool>& interrupt = interruptRequested();
  Film& film = outcome.film;
  const int blocksPerItem = std::max(1, kWorkPixels / b);

  runPasses(options.budget, options.showProgress, std::uint64_t(x1 - x0) * (y1 - y0), outcome, [&](int pass) {
    const auto sample = static_cast<std::uint32_t>(options.budget.firstSample + std::uint32_t(pass));
    const int bx0 = x0, by0 = y0;  // a fixed grid: see reuse_integrator.h
    int blocksX = (x1 - bx0 + b - 1) / b, blocksY = (y1 - by0 + b - 1) / b;
    int itemsX = (blocksX + blocksPerItem - 1) / blocksPerItem, itemsY = (blocksY + blocksPerItem - 1) / blocksPerItem;

    std::atomic<int> finished{0};
    tbb::parallel_for(tbb::blocked_range<int>(0, itemsX * itemsY, 1), [&](const tbb::blocked_range<int>& range) {
      enableFlushToZero();
      ThreadState& ts = threads.local();
      PixelSampler sampler(options.seed);
      double values[kMaxSensorChannels];
      for (int item = range.begin(); item != range.end(); ++item) {
        if (interrupt.load(std::memory_order_relaxed)) return;
        int ix = (item % itemsX) * blocksPerItem, iy = (item / itemsX) * blocksPerItem;
        for (int by = iy; by < std::min(iy + blocksPerItem, blocksY); ++by)
          for (int bx = ix; bx < std::min(ix + blocksPerItem, blocksX); ++bx) {
            // A block lies in one work item, so an interrupt leaves all its
            // pixels with the same count: resuming skips or renders it whole.
            if (alreadySampled(film, options.resume, options.resumeBase, std::max(x0, bx0 + bx * b),
                               std::max(y0, by0 + by * b), sample))
              continue;
            int n = 0;
            WavelengthSample lambda{};
            for (int y = std::max(y0, by0 + by * b); y < std::min(y1, by0 + (by + 1) * b); ++y)
              for (int x = std::max(x0, bx0 + bx * b); x < std::min(x1, bx0 + (bx + 1) * b); ++x) {
                sampler.start(x, y, sample);
                Vec2 pixel = sampler.next2D();
                Vec2 lens = sampler.next2D();
                double uLambda = sampler.next1D();  // drawn by every pixel: the dimensions stay aligned
                if (n == 0) lambda = wavelengths.sampleTuple(uLambda);
                CameraRay ray = scene.camera().generateRay(x + pixel.x, y + pixel.y, lens);
                ReuseRecorder recorder(ts.vertices[n]);
                ts.radiance[n] = tracer.trace(ray, lambda, sampler, ts.scratch, ts.stats, &recorder);
                ts.pixel[2 * n] = x;
                ts.pixel[2 * n + 1] = y;
                ++n;
              }
            if (n == 0) continue;
            gatherer.gather(std::span(ts.vertices.data(), n), lambda, std::span(ts.radiance.data(), n), *ts.block,
                            ts.stats);
            ts.weights->set(scene.sensor(), lambda, options.exposure);
            for (int p = 0; p < n; ++p) {
              ts.weights->apply(ts.radiance[p], values);
              film.add(ts.pixel[2 * p], ts.pixel[2 * p + 1], values);
            }
          }
        finished.fetch_add(1, std::memory_order_relaxed);
      }
    });
    return finished.load() == itemsX * itemsY;
  });

  collectStats(threads, outcome);
  return outcome;
}

}  // namespace phosphor
