#pragma once
// The parallel loop every integrator shares: work items on TBB's threads,
// each item run whole by one thread with that thread's own state (created
// once per thread, outside the sample loop), and for images, one pass over
// the pixel window in square tiles, polling for an interrupt between
// tiles. Which thread takes an item does not change the result: every
// sample draws from its own sampler stream, and an item's pixels are
// written by one thread in order.

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <atomic>

#include "core/output/render_progress.h"
#include "core/render/embree_scene.h"
#include "integrators/render_passes.h"

namespace phosphor {

inline constexpr int kTileSize = 16;  // pixels per side of a tile

// Runs work(item, state) for item = 0 … count − 1, with denormals flushed
// to zero (Embree) and `state` the running thread's entry of `threads`.
template <class State, class Work>
void forEachItem(int count, tbb::enumerable_thread_specific<State>& threads, Work&& work) {
  tbb::parallel_for(tbb::blocked_range<int>(0, count, 1), [&](const tbb::blocked_range<int>& range) {
    enableFlushToZero();
    State& state = threads.local();
    for (int item = range.begin(); item != range.end(); ++item) work(item, state);
  });
}

// Runs renderTile(tile, state) over the window cut into size × size tiles
// from its top-left corner, the last row and column clipped to it: the
// same grid in every pass. Once an interrupt is requested no further tile
// starts. Returns whether every tile ran, which decides whether the pass
// counts (runPasses).
template <class State, class RenderTile>
bool forEachTile(const PixelWindow& window, int size, tbb::enumerable_thread_specific<State>& threads,
                 RenderTile&& renderTile) {
  const int tilesX = (window.x1 - window.x0 + size - 1) / size;
  const int tiles = tilesX * ((window.y1 - window.y0 + size - 1) / size);
  std::atomic<bool>& interrupt = interruptRequested();
  std::atomic<int> finished{0};
  forEachItem(tiles, threads, [&](int item, State& state) {
    if (interrupt.load(std::memory_order_relaxed)) return;
    const int x = window.x0 + (item % tilesX) * size, y = window.y0 + (item / tilesX) * size;
    renderTile(PixelWindow{x, y, std::min(x + size, window.x1), std::min(y + size, window.y1)}, state);
    finished.fetch_add(1, std::memory_order_relaxed);
  });
  return finished.load() == tiles;
}

}  // namespace phosphor
