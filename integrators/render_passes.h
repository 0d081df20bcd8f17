#pragma once
// The pass loop every integrator shares: passes of one sample per pixel
// until the budget (a sample count, a time, or whichever ends first) or an
// interrupt, with progress on stderr. A pass that an interrupt cut short is
// not counted (its pixels have n or n + 1 samples; Film keeps counts).

#include <algorithm>
#include <atomic>
#include <cstdint>

#include "core/render_progress.h"
#include "integrators/path/path_integrator.h"

namespace phosphor {

// renderPass(pass) renders one whole pass (in parallel inside), polling
// interruptRequested() between work items.
template <class RenderPass>
void runPasses(const RenderBudget& budget, bool showProgress, std::uint64_t pixelsPerPass, RenderOutcome& outcome,
               RenderPass&& renderPass) {
  RenderProgress progress(showProgress);
  std::atomic<bool>& interrupt = interruptRequested();
  for (int pass = 0; pass < budget.samplesPerPixel; ++pass) {
    if (interrupt.load()) break;
    if (budget.seconds > 0.0 && pass > 0 && progress.elapsedSeconds() >= budget.seconds) break;
    renderPass(pass);
    if (interrupt.load()) break;  // this pass did not reach every pixel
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
