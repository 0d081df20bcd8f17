#pragma once
// Settings of the spectral path tracer, with their defaults. Read from the
// scene's "render" block and the command line (tools/), nowhere else.

#include <stdexcept>
#include <string>

namespace phosphor {

enum class DispersionMode {
  kMis,                // every lane stays alive and MIS weights them (DESIGN.md §3)
  kTerminateSecondary  // the mainstream choice: the hero carries on alone
};

// Which techniques close a path at a vertex. Only `kMis` is a renderer; the
// other two are diagnostics that must converge to the same image (the
// validation suite's estimator-consistency test): a visibility or MIS-weight
// fault in one technique shows up as a difference.
enum class Technique {
  kMis,   // light sampling and BSDF sampling, balance heuristic over both and every lane
  kBsdf,  // BSDF sampling alone; point and spot lights, which it cannot hit, by light sampling
  kNee    // light sampling alone; emission seen directly or through a delta bounce by BSDF sampling
};

struct PathSettings {
  int maxDepth = 16;  // scattering events: 1 = direct lighting (docs/scene-format.md, max_depth)
  int russianRouletteDepth = 3;  // first bounce at which paths may be terminated
  DispersionMode dispersion = DispersionMode::kMis;
  Technique technique = Technique::kMis;
};

// The names the scene and the command line use; std::runtime_error names
// the choices for anything else.
inline DispersionMode dispersionModeFromName(const std::string& name) {
  if (name == "mis") return DispersionMode::kMis;
  if (name == "terminate") return DispersionMode::kTerminateSecondary;
  throw std::runtime_error("unknown dispersion mode '" + name + "' (available: mis, terminate)");
}

inline Technique techniqueFromName(const std::string& name) {
  if (name == "mis") return Technique::kMis;
  if (name == "bsdf") return Technique::kBsdf;
  if (name == "nee") return Technique::kNee;
  throw std::runtime_error("unknown --technique '" + name + "' (available: mis, bsdf, nee)");
}

inline const char* nameOf(DispersionMode m) { return m == DispersionMode::kMis ? "mis" : "terminate"; }

inline const char* nameOf(Technique t) {
  return t == Technique::kMis ? "mis" : t == Technique::kBsdf ? "bsdf" : "nee";
}

}  // namespace phosphor
