#include "path_integrator.h"

#include <oneapi/tbb/enumerable_thread_specific.h>

#include "integrators/light_group_channels.h"
#include "integrators/path/path_thread.h"
#include "integrators/path/path_tracer.h"
#include "integrators/render_passes.h"
#include "integrators/tile_loop.h"

namespace phosphor {

RenderOutcome renderPathTraced(const Scene& scene, const WavelengthDistribution& wavelengths,
                               const PathRenderOptions& options) {
  const PixelWindow window = pixelWindow(scene.cameraDesc());
  RenderOutcome outcome = startingOutcome(scene, options.resume);
  Film& film = outcome.film;
  PathTracer tracer(scene, options.path);
  tbb::enumerable_thread_specific<PathThread> threads([&] { return PathThread(tracer, options.seed); });
  const std::size_t sensorChannels = scene.sensor().size(), perGroup = groupedChannelCount(scene.sensor());

  runPasses(options.budget, options.showProgress, window.pixels(), outcome, [&](int pass) {
    const auto sample = static_cast<std::uint32_t>(options.budget.firstSample + std::uint32_t(pass));
    return forEachTile(window, kTileSize, threads, [&](const PixelWindow& tile, PathThread& ts) {
      PixelSampler& sampler = ts.sampler;
      for (int y = tile.y0; y < tile.y1; ++y)
        for (int x = tile.x0; x < tile.x1; ++x) {
          if (alreadySampled(film, options.resume, options.resumeBase, x, y, sample)) continue;
          sampler.start(x, y, sample);
          Vec2 pixel = sampler.next2D();
          Vec2 lens = sampler.next2D();
          WavelengthSample lambda = wavelengths.sampleTuple(sampler.next1D());
          CameraRay ray = scene.camera().generateRay(x + pixel.x, y + pixel.y, lens);
          LaneSpectrum r = tracer.trace(ray, lambda, sampler, ts.scratch, ts.stats);
          ts.weights->set(scene.sensor(), lambda, options.exposure);
          ts.weights->apply(r, ts.values.data());
          if (!ts.scratch.groupRadiance.empty())
            ts.weights->applyGroups(ts.scratch.groupRadiance, perGroup, ts.values.data() + sensorChannels);
          film.add(x, y, ts.values.data());
        }
    });
  });
  collectStats(threads, outcome);
  return outcome;
}

}  // namespace phosphor
