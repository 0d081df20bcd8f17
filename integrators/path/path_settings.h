#pragma once
// Settings of the spectral path tracer, with their defaults: converted from
// the render settings (core/scene/render_settings.h) by pathSettingsOf, in
// one place.

#include "core/scene/render_settings.h"

namespace phosphor {

// What Russian roulette weighs a path's survival on (path_walk.cpp): the
// largest of its lanes' throughputs, or their mean, which the pixel's boost
// scales (roulette_boost.h).
enum class RouletteWeight { kLargestLane, kLaneMean };

// Roulette once a path's bounces reach `depth` (PathWalk::advance), on
// `weight`.
struct RouletteRule {
  int depth;
  RouletteWeight weight;
};

struct PathSettings {
  int maxDepth = 16;  // scattering events: 1 = direct lighting (docs/scene-format.md, max_depth)
  int russianRouletteDepth = 5;  // first bounce at which paths may be terminated (docs/performance.md, "Russian roulette from the fifth vertex")
  // The path integrator's roulette: on the lanes' mean weight, scaled by
  // each pixel's brightness and from kBoostedRouletteDepth on, with a
  // branch more in the darkest pixels (roulette_boost.h), instead of on the
  // largest lane's throughput alone from russianRouletteDepth. Path reuse
  // and the sensors keep the latter.
  bool rouletteByPixel = true;
  RouletteWeight rouletteWeight = RouletteWeight::kLargestLane;  // the boosted roulette sets kLaneMean
  // Continuations per first vertex (path_tracer.cpp, "Splitting"): 1 does not split.
  int firstVertexBranches = kDefaultBranches;
  DispersionMode dispersion = DispersionMode::kMis;
  Technique technique = Technique::kMis;
};

inline PathSettings pathSettingsOf(const RenderSettings& r) {
  PathSettings p;
  p.maxDepth = r.maxDepth;
  p.dispersion = r.dispersion;
  p.technique = r.technique;
  p.firstVertexBranches = r.branches;
  return p;
}

}  // namespace phosphor
