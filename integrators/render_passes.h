#pragma once
// The pass loop every integrator shares: passes of one sample per pixel
// until the budget (a sample count, a time, or whichever ends first) or an
// interrupt, with progress on stderr. A pass that an interrupt cut short is
// not counted (its pixels have n or n + 1 samples; Film keeps counts).

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/output/render_progress.h"
#include "core/render/film.h"
#include "core/render/pixel_window.h"
#include "core/render/scene.h"
#include "integrators/light_group_channels.h"
#include "integrators/render_outcome.h"
#include "integrators/spectral_estimate.h"

namespace phosphor {

// An empty outcome whose film has one channel per sensor channel (and the
// light groups' blocks, integrators/light_group_channels.h) and holds
// the camera's pixel window (the crop, else the whole image). Throws
// when the sensor has more channels than the estimate can hold.
inline RenderOutcome emptyOutcome(const Scene& scene) {
  if (scene.sensor().size() > kMaxSensorChannels)
    throw std::runtime_error("the sensor has more than " + std::to_string(kMaxSensorChannels) + " channels");
  const CameraDesc& cam = scene.cameraDesc();
  return RenderOutcome{Film(cam.width, cam.height, pixelWindow(cam), filmChannelsOf(scene))};
}

// The outcome a render starts from: empty, or a copy of the film it
// resumes (null: none).
inline RenderOutcome startingOutcome(const Scene& scene, const Film* resume) {
  RenderOutcome outcome = emptyOutcome(scene);
  if (resume) {
    if (resume->channels() != outcome.film.channels() || resume->width() != outcome.film.width() ||
        resume->height() != outcome.film.height() || resume->window() != outcome.film.window())
      throw std::runtime_error("the image to resume has other channels, another size or another crop than this render");
    outcome.film = *resume;
  }
  return outcome;
}

// Whether a pixel of `film` already holds sample `sample` when resuming
// `resume` (null: not resuming), whose first sample index was resumeBase.
inline bool alreadySampled(const Film& film, const Film* resume, std::uint32_t resumeBase, int x, int y,
                           std::uint32_t sample) {
  return resume && film.count(x, y) + resumeBase > sample;
}

// Adds every thread's path statistics (threads: TBB enumerable_thread_specific
// of states with a PathStats member `stats`) to the outcome.
template <class Threads>
void collectStats(const Threads& threads, RenderOutcome& outcome) {
  for (const auto& ts : threads) {
    outcome.paths += ts.stats.paths;
    outcome.rays += ts.stats.rays;
    outcome.nonFinite += ts.stats.nonFinite;
  }
}

// renderPass(pass) renders one pass (in parallel inside), polling
// interruptRequested() between work items, and returns whether it finished
// every work item. That, not the interrupt flag after it, decides whether
// the pass counts: a signal that lands after the last item leaves a whole
// pass, and phosphor:spp must say so.
template <class RenderPass>
void runPasses(const RenderBudget& budget, bool showProgress, std::uint64_t pixelsPerPass, RenderOutcome& outcome,
               RenderPass&& renderPass) {
  RenderProgress progress(showProgress);
  std::atomic<bool>& interrupt = interruptRequested();
  for (int pass = 0; pass < budget.samplesPerPixel; ++pass) {
    if (interrupt.load()) break;
    if (budget.seconds > 0.0 && pass > 0 && progress.elapsedSeconds() >= budget.seconds) break;
    if (!renderPass(pass)) break;  // cut short: not every pixel has this sample
    outcome.passes = pass + 1;
    double fraction = double(pass + 1) / budget.samplesPerPixel;
    if (budget.seconds > 0.0) fraction = std::max(fraction, std::min(1.0, progress.elapsedSeconds() / budget.seconds));
    progress.update(fraction, (pass + 1) * pixelsPerPass);
  }
  progress.finish();
  outcome.seconds = progress.elapsedSeconds();
  outcome.interrupted = interrupt.load();
}

}  // namespace phosphor
