#pragma once
// One path's state as PathTracer::trace walks it, vertex by vertex: the
// tuple it carries, the running products of the MIS bookkeeping, where its
// contributions go, and the ray to trace next. trace() decides what happens
// at a vertex (which technique, splitting, path reuse); PathWalk does the
// arithmetic those decisions need, so that each formula of DESIGN.md §3 is
// written once.
//
// The MIS bookkeeping (DESIGN.md §3, "Practicalities"). Along the path we
// carry, per lane, two running products with a common scale M:
//
//   beta[j] = F_j / M     F_j = f(x̄_prefix, λ_j): BSDF values and cosines so far
//   pi[k]   = P_k / M     P_k = p(x̄_prefix | λ_k): the pdf with which hero λ_k
//                          would have sampled the same prefix
//
// Equation (3.1) only ever needs F_j / Σ P_k, in which M cancels, so after
// every bounce we rescale by M = max_k P_k: pi stays in [0, 1] and cannot
// overflow however long the path, and a lane whose pdf underflows to zero
// simply drops out of the denominator. The hero's own pi[0] is positive
// because the hero sampled the path.
//
// At a vertex, a contribution closes the path with technique t ∈ {light
// sample, BSDF sample}; its denominator is Σ_k pi[k] · (p_L(λ_k) + p_B(λ_k)),
// with p_L the light selection probability at λ_k times the solid-angle pdf
// of the point, and p_B the BSDF's pdf at λ_k. When a BSDF-sampled ray hits
// an emitter, pi already contains p_B; the light-sampling term uses the pi
// from before that bounce (piBefore, kept in the same scale). Delta events
// (specular bounces, point lights) have no competing technique.
//
// Fluorescence (docs/fluorescence.md §2). At a fluorescent vertex the path
// takes the elastic term (the diffuse model, beta / P_e) or shifts: the
// prefix closes with A_m = beta_m / ((1 − P_e) Σ pi), a tuple of excitation
// wavelengths ν is drawn from the material's pdf g, and from then on every
// contribution c (in the new lanes) reaches the camera lanes through
// toCamera · c, with toCamera ← toCamera · diag(A) · K, K_mn = κ(ν_n → λ_m)
// / g(ν_n). The bookkeeping restarts at beta = pi = 1, and the vertex's
// re-emission lobe is a unit-albedo Lambertian (κ is in the map).

#include <cstddef>
#include <optional>
#include <vector>

#include "core/render/frame.h"
#include "core/render/lights.h"
#include "core/render/materials/material.h"
#include "core/render/scene.h"
#include "integrators/path/path_tracer.h"

namespace phosphor {

// A direction is usable only where the geometric and shading normals agree
// on the side; otherwise light would leak through the surface.
inline bool sameSide(const Vec3& wiWorld, const Vec3& ng, float wiLocalZ) {
  return (glm::dot(wiWorld, ng) > 0.0f) == (wiLocalZ > 0.0f);
}

class PathWalk {
 public:
  // Starts at beta = pi = 1 in the camera's tuple, with the lamps evaluated
  // there (scratch.powers) and no reflectance kept yet.
  PathWalk(const WavelengthSample& camera, const LightSet& lights, PathScratch& scratch);
  PathWalk(const PathWalk&) = delete;  // the sink may point at the walk's own radiance
  PathWalk& operator=(const PathWalk&) = delete;

  const WavelengthSample& tuple() const { return *tuple_; }
  bool shifted() const { return shifted_; }
  // The last bounce was a delta (or there was none: the camera vertex), so
  // no light-sampling technique competes for what it reaches.
  bool lastDelta() const { return lastDelta_; }
  const LanePowers& powers() const { return scratch_.powers; }
  const LaneSpectrum& beta() const { return beta_; }
  const LaneSpectrum& pi() const { return pi_; }

  // The ray to trace next: the camera's (or a surface start's), then each
  // bounce's (advance).
  const Vec3& origin() const { return origin_; }
  const Vec3& direction() const { return direction_; }
  void startAlong(const Vec3& origin, const Vec3& direction) { origin_ = origin, direction_ = direction; }

  // A material's reflectance table at the tuple's lanes (TupleReflectances);
  // null for a material with none, or without a scene index (-1).
  const LaneSpectrum* reflectance(const Material& material, int materialIndex);

  // Emission reached by the last ray at `hit`, weighted against the light
  // sample that could have found it (when lightSampling) whose share of the
  // techniques is `lightShare` (1, or 1/k right after a k-way split).
  void addEmission(const SurfaceHit& hit, bool lightSampling, double lightShare);
  // A visible light sample's term, with f the BSDF toward it; bsdfPdf is the
  // BSDF's pdf there (times its sample count) when BSDF sampling competes.
  void addLightSample(const LightSample& ls, const LaneSpectrum& f, const std::optional<LaneSpectrum>& bsdfPdf);

  // Continues from `here` along the sampled direction: the MIS bookkeeping,
  // Russian roulette from depth + 1 ≥ roulette.depth, and the next ray.
  // False when the path ends.
  bool advance(const std::optional<BsdfSample>& bs, const Frame& frame, const Vec3& ng, const SurfacePoint& here,
               double uRoulette, int depth, const RouletteRule& roulette);

  // The fluorescent shift (above): closes the prefix with 1 / ((1 − P_e) Σ
  // pi) and goes on in `excitation`'s lanes through `kernel` (κ(ν_n → λ_m)
  // of the material). False when the prefix has no pdf left.
  bool shift(const WavelengthSample& excitation, const Fluorescence& kernel, double elastic);
  void scaleBeta(double factor) { beta_ *= factor; }

  // The dispersion alternative (DispersionMode::kTerminateSecondary): the
  // hero carries on alone.
  void keepHeroOnly();

  // Path reuse takes the suffix from here: its contributions go to `suffix`
  // and its bookkeeping restarts, while roulette keeps the whole path's.
  void takeSuffix(LaneSpectrum* suffix);

  // Splitting: from now on every term counts `share`.
  void setShare(double share) { share_ = share; }
  // A branch's start at the split vertex: its beta and pi, in the camera's
  // tuple (the last branch may have shifted). True if the tuple changed back.
  bool restart(const LaneSpectrum& beta, const LaneSpectrum& pi);

  // The pixel's radiance; a non-finite one (or suffix) is zeroed and counted.
  LaneSpectrum finish(PathStats& stats);

 private:
  void contribute(std::size_t light, const LaneSpectrum& term);

  const WavelengthSample& camera_;
  const LightSet& lights_;
  PathScratch& scratch_;
  const WavelengthSample* tuple_;
  WavelengthSample shiftedTuple_;
  bool shifted_ = false;
  LaneMatrix toCamera_;  // camera lane k's share of lane m's contributions, once shifted
  LaneSpectrum beta_{1.0}, pi_{1.0}, piBefore_{0.0};
  LaneSpectrum prefixBeta_{1.0}, prefixPi_{1.0};  // what a reuse suffix leaves out of its own
  bool lastDelta_ = true;
  LaneSpectrum radiance_{0.0};
  LaneSpectrum* sink_ = &radiance_;  // where contributions go: the pixel, or the reuse suffix
  double share_ = 1.0;               // a branch's weight, 1/k, once the path has split
  Vec3 origin_{0.0f}, direction_{0.0f};
  Vec3 vertex_{0.0f};  // the surface point the ray left, where its light sample was selected
};

}  // namespace phosphor
