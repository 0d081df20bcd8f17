#pragma once
// What every integrator that renders an image is asked for (a budget) and
// returns (a film and its statistics). Knows no integrator, so that the
// shared pass loop (render_passes.h) and each integrator can include it.

#include <cstdint>

#include "core/render/film.h"

namespace phosphor {

struct RenderBudget {
  int samplesPerPixel = 64;
  double seconds = 0.0;  // 0: no time limit
  // Sample index of the first pass: a render split into parts with
  // disjoint sample ranges and the same seed merges (phosphor merge) into
  // the render of the whole range.
  std::uint32_t firstSample = 0;
};

struct RenderOutcome {
  Film film;
  std::uint64_t paths = 0, rays = 0, nonFinite = 0;
  int passes = 0;  // passes finished over every pixel
  double seconds = 0.0;
  bool interrupted = false;
};

}  // namespace phosphor
