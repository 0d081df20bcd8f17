#pragma once
// Settings of the spectral path tracer, with their defaults: converted from
// the render settings (core/scene/render_settings.h) by pathSettingsOf, in
// one place.

#include "core/scene/render_settings.h"

namespace phosphor {

struct PathSettings {
  int maxDepth = 16;  // scattering events: 1 = direct lighting (docs/scene-format.md, max_depth)
  int russianRouletteDepth = 5;  // first bounce at which paths may be terminated (docs/performance.md, "Russian roulette from the fifth vertex")
  // The path integrator's roulette: weighted by each pixel's brightness and
  // from kBoostedRouletteDepth on, with a branch more in the darkest pixels
  // (roulette_boost.h), instead of on the throughput alone from
  // russianRouletteDepth. Path reuse and the sensors keep the latter.
  bool rouletteByPixel = true;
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
