#include "path_integrator.h"

#include <oneapi/tbb/enumerable_thread_specific.h>

#include <optional>
#include <vector>

#include "integrators/light_group_channels.h"
#include "integrators/path/path_thread.h"
#include "integrators/path/path_tracer.h"
#include "integrators/path/roulette_boost.h"
#include "integrators/render_passes.h"
#include "integrators/tile_loop.h"

namespace phosphor {

namespace {

// Traces the pilot the roulette boosts are made of (roulette_boost.h): one
// sample per block in its own randomisation, with no boost, not added to
// the film, and outside the render's path counts.
template <class Threads, class TraceSample>
void tracePilot(RouletteBoost& boost, Threads& threads, std::size_t sensorChannels, TraceSample&& traceSample) {
  auto brightness = [&](PixelCoord block, PathThread& ts) {
    const PixelCoord p = RouletteBoost::pilotPixel(block);
    ts.sampler.start(p.x, p.y, 0, kPilotBatch);
    ts.scratch.pixelDarkness = 1.0;
    PathStats uncounted;
    traceSample(p.x, p.y, ts, uncounted);
    double sum = 0.0;
    for (std::size_t c = 0; c < sensorChannels; ++c) sum += ts.values[c];
    return sum;
  };
  forEachTile(boost.pilotBlocks(), kTileSize, threads, [&](const PixelWindow& tile, PathThread& ts) {
    for (int by = tile.y0; by < tile.y1; ++by)
      for (int bx = tile.x0; bx < tile.x1; ++bx) boost.setPilot({bx, by}, brightness({bx, by}, ts));
  });
  const std::vector<PixelCoord>& grid = boost.gridBlocks();
  forEachItem(int(grid.size()), threads,
              [&](int i, PathThread& ts) { boost.setGridPilot(std::size_t(i), brightness(grid[std::size_t(i)], ts)); });
  boost.finish();
}

}  // namespace

RenderOutcome renderPathTraced(const Scene& scene, const WavelengthDistribution& wavelengths,
                               const PathRenderOptions& options) {
  const PixelWindow window = pixelWindow(scene.cameraDesc());
  RenderOutcome outcome = startingOutcome(scene, options.resume);
  Film& film = outcome.film;
  // Roulette from the third vertex on, on the lanes' mean weight scaled by
  // each pixel's brightness, and a branch more in the darkest pixels
  // (roulette_boost.h), unless rouletteByPixel is off.
  const bool byPixel = options.path.rouletteByPixel;
  PathSettings settings = options.path;
  if (byPixel) {
    settings.russianRouletteDepth = kBoostedRouletteDepth;
    settings.rouletteWeight = RouletteWeight::kLaneMean;
  }
  PathTracer tracer(scene, settings);
  tbb::enumerable_thread_specific<PathThread> threads([&] { return PathThread(tracer, options.seed); });
  const std::size_t sensorChannels = scene.sensor().size(), perGroup = groupedChannelCount(scene.sensor());

  // One sample of pixel (x, y) from the sampler's current start, its
  // channels in ts.values.
  auto traceSample = [&](int x, int y, PathThread& ts, PathStats& stats) {
    PixelSampler& sampler = ts.sampler;
    Vec2 pixel = sampler.next2D();
    Vec2 lens = sampler.next2D();
    WavelengthSample lambda = wavelengths.sampleTuple(sampler.next1D());
    CameraRay ray = scene.camera().generateRay(x + pixel.x, y + pixel.y, lens);
    LaneSpectrum r = tracer.trace(ray, lambda, sampler, ts.scratch, stats);
    ts.weights->set(scene.sensor(), lambda, options.exposure);
    ts.weights->apply(r, ts.values.data());
    if (!ts.scratch.groupRadiance.empty())
      ts.weights->applyGroups(ts.scratch.groupRadiance, perGroup, ts.values.data() + sensorChannels);
  };

  std::optional<RouletteBoost> boost;
  runPasses(options.budget, options.showProgress, window.pixels(), outcome, [&](int pass) {
    if (byPixel && !boost) {  // in the first pass, so that the render's time includes it
      boost.emplace(window, scene.cameraDesc().width, scene.cameraDesc().height);
      tracePilot(*boost, threads, sensorChannels, traceSample);
    }
    const auto sample = static_cast<std::uint32_t>(options.budget.firstSample + std::uint32_t(pass));
    return forEachTile(window, kTileSize, threads, [&](const PixelWindow& tile, PathThread& ts) {
      for (int y = tile.y0; y < tile.y1; ++y)
        for (int x = tile.x0; x < tile.x1; ++x) {
          if (alreadySampled(film, options.resume, options.resumeBase, x, y, sample)) continue;
          ts.sampler.start(x, y, sample);
          ts.scratch.pixelDarkness = byPixel ? boost->darkness(x, y) : 1.0;
          traceSample(x, y, ts, ts.stats);
          film.add(x, y, ts.values.data());
        }
    });
  });
  collectStats(threads, outcome);
  return outcome;
}

}  // namespace phosphor
