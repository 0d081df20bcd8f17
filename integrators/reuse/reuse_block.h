#pragma once
// The path-reuse estimator over one block of pixels (DESIGN.md §4):
//
//   ⟨L_i⟩ += Σ_k  g_i(y_k) / Σ_l p(y_k | x_l)                               (4.1)
//
// over the block's pixels k, l, the receiver i's own included. g_i(y) is
// f_s(x_i → y)·cos θ_x · |cos θ_y| / d² times the suffix radiance leaving y_k;
// p(y | x_l) = |cos θ_l| / π · |cos θ_y| / d² · V(x_l, y) is the area-measure
// pdf with which x_l's cosine sampling produces y, visibility included (a
// neighbour that cannot see y_k could not have sampled it; leaving V out
// would make the weights sum to less than one).
//
// Why one block rather than a sliding window: when every pixel of a block
// uses the same set of techniques, the visibilities V(x_l, y_k) that the
// denominators need are exactly the connections the numerators need, so a
// block of n pixels costs n − 1 shadow rays per pixel. A window per pixel
// would need the visibility of every technique of every window it is in.
// The grid of blocks is fixed: reuse_integrator.cpp lays it from the
// top-left pixel of the pixel window (the crop, else the whole image), the
// same in every pass, so block edges stay where they are
// (reuse_integrator.h says why a grid moved per pass was worse).
//
// Sides: y_k's suffix holds for the side of y_k that x_k sees (both the
// geometric and the shading normal). A receiver or technique that sees the
// other side is not a technique for that sample: it samples a different
// point of the (surface, side) domain. Hence the denominator of sample k is
// the same for every receiver, and is computed once.
//
// Unbiased: conditional on the primary vertices and the wavelength tuple,
// the y_k are independent samples of the techniques p(· | x_k), and (4.1)
// is the balance heuristic over them, with p(y | x_i) > 0 wherever
// g_i(y) > 0. DESIGN.md §4 and the z-tests in tests/render/.

#include <array>
#include <cstdint>
#include <span>

#include "core/render/scene.h"
#include "integrators/path/path_tracer.h"
#include "integrators/reuse/reuse_vertices.h"

namespace phosphor {

inline constexpr int kMaxReuseBlockPixels = 64;  // blocks of up to 8 × 8

// Per-thread scratch: the visibility matrix and the denominators.
struct ReuseBlockScratch {
  std::array<std::uint8_t, kMaxReuseBlockPixels * kMaxReuseBlockPixels> visible{};  // [l * n + k]
  std::array<double, kMaxReuseBlockPixels> inverseDensity{};                     // 1 / Σ_l p(y_k | x_l)
};

class ReuseBlock {
 public:
  explicit ReuseBlock(const Scene& scene) : scene_(scene) {}

  // Adds the reused contributions (4.1) to radiance[i] for every receiver
  // of the block; radiance[i] holds the pixel's own path's other terms.
  void gather(std::span<const ReuseVertices> pixels, const WavelengthSample& lambda,
              std::span<LaneSpectrum> radiance, ReuseBlockScratch& scratch, PathStats& stats) const;

  // The balance weights p(y_k | x_l) V / Σ_m p(y_k | x_m) V of every
  // technique l for sample k, after gather() filled the scratch (tests).
  static void weights(std::span<const ReuseVertices> pixels, int sample, const ReuseBlockScratch& scratch,
                      std::span<double> out);

 private:
  bool visible(const ReuseVertices& from, const ReuseVertices& to) const;

  const Scene& scene_;
};

}  // namespace phosphor
