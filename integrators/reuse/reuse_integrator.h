#pragma once
// The path-reuse integrator (DESIGN.md §4): every pixel traces its camera
// path with the spectral path tracer, keeps its diffuse primary and
// secondary vertices (reuse_vertices.h), and then gathers, in blocks of
// B × B pixels, the secondary vertices of the whole block by the balance
// heuristic over the block's primary vertices (reuse_block.h).
//
// - One wavelength tuple per block and pass, drawn where the block's first
//   pixel would draw its own, so that the spectral estimator of §3 holds
//   across the reused paths (they all carry the same lanes). With B = 1
//   the integrator is the path tracer, sample for sample.
// - The block grid is fixed. Every pixel of a block then sees, over the
//   passes, one pixel's Owen-scrambled sequence of tuples, which is
//   stratified; a grid moved per pass would hand each pixel tuples from
//   different pixels' sequences, unstratified. Measured on the FL11 Cornell
//   box (128², 400 spp, B = 2): a moving grid gave 1.6× the path tracer's
//   MSE, the fixed grid 0.61× (the spectral noise of the lamp's edges).
// - Pixels whose primary vertex is not diffuse (glass, metal, lights, the
//   sky) keep their own path and take no part. A non-diffuse secondary
//   vertex is not offered; its pixel's path goes on through it as usual.
//   Reusing a glossy y would need its BSDF re-evaluated for the new
//   direction, and the suffix was sampled for the old one: coverage would
//   not hold. Skipping it is unbiased, because the integral splits into
//   diffuse and non-diffuse y, each estimated by its own technique set.
// - Memory: a block's records (sizeof(ReuseVertices) = 136 bytes per
//   pixel) and its B² × B² visibility matrix live in per-thread scratch;
//   nothing per image beyond the film.
// - Cost: B² − 1 shadow rays per pixel (the connections, which are also
//   the visibilities of the denominators).

#include "integrators/path/path_integrator.h"

namespace phosphor {

struct ReuseSettings {
  int block = 3;  // B: pixels per side of a reuse block, 1 to 8 (3: README, "Path reuse")
};

RenderOutcome renderWithReuse(const Scene& scene, const WavelengthDistribution& wavelengths,
                              const PathRenderOptions& options, const ReuseSettings& reuse);

}  // namespace phosphor
