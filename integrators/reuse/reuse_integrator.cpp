#include "reuse_integrator.h"

#include <oneapi/tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <array>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>

#include "integrators/path/path_thread.h"
#include "integrators/path/path_tracer.h"
#include "integrators/render_passes.h"
#include "integrators/reuse/reuse_block.h"
#include "integrators/reuse/reuse_vertices.h"
#include "integrators/tile_loop.h"

namespace phosphor {
namespace {

// A block's records and gather scratch, per thread: nothing per image.
struct ReuseThread : PathThread {
  using PathThread::PathThread;

  std::unique_ptr<ReuseBlockScratch> block = std::make_unique<ReuseBlockScratch>();
  std::array<ReuseVertices, kMaxReuseBlockPixels> vertices;
  std::array<LaneSpectrum, kMaxReuseBlockPixels> radiance;
};

}  // namespace

RenderOutcome renderWithReuse(const Scene& scene, const WavelengthDistribution& wavelengths,
                              const PathRenderOptions& options, const ReuseSettings& reuse) {
  const int b = reuse.block;
  if (b < 1 || b * b > kMaxReuseBlockPixels)
    throw std::runtime_error("the reuse block must be 1 to 8 pixels wide, got " + std::to_string(b));
  // The suffixes it shares between pixels mix every light's contributions.
  if (scene.lightGroups().size() > 1) {
    std::string names;
    for (const std::string& g : scene.lightGroups()) names += (names.empty() ? "" : ", ") + g;
    throw std::runtime_error("render.integrator 'reuse' does not split light groups, and the scene has " +
                             std::to_string(scene.lightGroups().size()) + " (" + names +
                             "): render with the integrator 'path', or put the lights in one group");
  }
  if (options.path.russianRouletteDepth < 2)
    throw std::logic_error("reuse needs the first bounce free of Russian roulette");
  const PixelWindow window = pixelWindow(scene.cameraDesc());
  RenderOutcome outcome = startingOutcome(scene, options.resume);
  Film& film = outcome.film;
  PathTracer tracer(scene, options.path);
  ReuseBlock gatherer(scene);
  tbb::enumerable_thread_specific<ReuseThread> threads([&] { return ReuseThread(tracer, options.seed); });

  // One block: its pixels' paths on one wavelength tuple, then (4.1).
  auto renderBlock = [&](const PixelWindow& block, std::uint32_t sample, ReuseThread& ts) {
    PixelSampler& sampler = ts.sampler;
    WavelengthSample lambda{};
    int n = 0;
    for (int y = block.y0; y < block.y1; ++y)
      for (int x = block.x0; x < block.x1; ++x, ++n) {
        sampler.start(x, y, sample);
        Vec2 pixel = sampler.next2D();
        Vec2 lens = sampler.next2D();
        double uLambda = sampler.next1D();  // drawn by every pixel: the dimensions stay aligned
        if (n == 0) lambda = wavelengths.sampleTuple(uLambda);
        CameraRay ray = scene.camera().generateRay(x + pixel.x, y + pixel.y, lens);
        ReuseRecorder recorder(ts.vertices[n]);
        ts.radiance[n] = tracer.trace(ray, lambda, sampler, ts.scratch, ts.stats, &recorder);
      }
    gatherer.gather(std::span(ts.vertices.data(), n), lambda, std::span(ts.radiance.data(), n), *ts.block,
                    ts.stats);
    ts.weights->set(scene.sensor(), lambda, options.exposure);
    n = 0;
    for (int y = block.y0; y < block.y1; ++y)
      for (int x = block.x0; x < block.x1; ++x, ++n) {
        ts.weights->apply(ts.radiance[n], ts.values.data());
        film.add(x, y, ts.values.data());
      }
  };

  // Tiles of whole blocks, laid from the window's top-left pixel in every
  // pass: the fixed block grid (reuse_integrator.h). A block lies in one
  // tile, so an interrupt leaves all its pixels with the same count, and
  // resuming skips or renders it whole.
  const int tileSize = std::max(1, kTileSize / b) * b;
  runPasses(options.budget, options.showProgress, window.pixels(), outcome, [&](int pass) {
    const auto sample = static_cast<std::uint32_t>(options.budget.firstSample + std::uint32_t(pass));
    return forEachTile(window, tileSize, threads, [&](const PixelWindow& tile, ReuseThread& ts) {
      for (int y = tile.y0; y < tile.y1; y += b)
        for (int x = tile.x0; x < tile.x1; x += b) {
          if (alreadySampled(film, options.resume, options.resumeBase, x, y, sample)) continue;
          renderBlock(PixelWindow{x, y, std::min(x + b, tile.x1), std::min(y + b, tile.y1)}, sample, ts);
        }
    });
  });
  collectStats(threads, outcome);
  return outcome;
}

}  // namespace phosphor
