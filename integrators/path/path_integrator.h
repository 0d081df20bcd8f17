#pragma once
// The spectral path tracing integrator: owns the passes, the tiles, the
// threads and the film; each camera path is traced by PathTracer.
//
// A render is a sequence of passes of one sample per pixel over 16×16
// tiles (TBB). Sample s of pixel (x, y) draws every random number from
// PixelSampler(seed) at (x, y, s), and a tile's pixels are written by one
// thread at a time in sample order, so the film is bit-identical for any
// thread count. The budget is a sample count, a time, or both (whichever
// ends first); an interrupt stops between tiles, leaving every pixel with
// either n or n + 1 finished samples (Film keeps per-pixel counts).

#include <cstdint>
#include <string>

#include "core/render/film.h"
#include "core/render/scene.h"
#include "integrators/path/path_settings.h"
#include "integrators/render_outcome.h"  // RenderBudget, RenderOutcome
#include "spectral/wavelength_distribution.h"

namespace phosphor {

struct PathRenderOptions {
  PathSettings path;
  RenderBudget budget;
  // Resuming: the film to continue (its pixels keep their samples), and
  // the sample index of a pixel's first sample (the original render's
  // firstSample). A pixel with c samples is rendered at sample index
  // resumeBase + c and skipped before it, so the result is the render an
  // uninterrupted run would have made.
  const Film* resume = nullptr;
  std::uint32_t resumeBase = 0;
  std::uint32_t seed = 0;
  double exposure = 1.0;
  bool showProgress = false;
};

RenderOutcome renderPathTraced(const Scene& scene, const WavelengthDistribution& wavelengths,
                               const PathRenderOptions& options);

}  // namespace phosphor
