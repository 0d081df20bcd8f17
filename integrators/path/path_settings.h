#pragma once
// Settings of the spectral path tracer, with their defaults. Read from the
// scene's "render" block and the command line (tools/), nowhere else.

namespace phosphor {

enum class DispersionMode {
  kMis,                // every lane stays alive and MIS weights them (DESIGN.md §3)
  kTerminateSecondary  // the mainstream choice: the hero carries on alone
};

struct PathSettings {
  int maxDepth = 16;           // number of bounces after the camera vertex
  int russianRouletteDepth = 3;  // first bounce at which paths may be terminated
  DispersionMode dispersion = DispersionMode::kMis;
};

}  // namespace phosphor
