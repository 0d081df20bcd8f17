#pragma once
// Russian roulette weighted by the pixel's brightness. A path survives a
// roulette step with probability min(0.95, b · w), w the mean of its lanes'
// throughputs (each the weight a one-wavelength tracer would carry,
// path_walk.cpp) and b the boost of its pixel:
//
//   b(x, y) = min(D(x, y), 8),   D = max(L_typical / I(x, y), 1)
//
// with I the pixel's brightness, L_typical six times the frame's median
// pixel, and D the pixel's darkness. This is the weight window of Vorba and Křivánek
// (adjoint-driven Russian roulette and splitting, SIGGRAPH 2016) with a
// frame-wide constant standing in for their cached adjoint (the splitting
// half is below). The boost keeps long paths alive where relative error is
// worst, in dark, indirectly lit pixels, where deep bounces carry a larger
// share of the value. Bright pixels keep b = 1 and may lose their paths
// from the third vertex on (kBoostedRouletteDepth), which pays for it.
// The factor 6, the clamp at 8, the lanes' mean and the third vertex are
// measured choices (docs/performance.md, "Roulette weighted by the pixel's
// brightness" and "Roulette on the lanes' mean, boosted twice as much").
//
// Both L_typical and I come from a pilot: one sample per 2×2 block of pixels (at
// the block's top-left pixel), traced before the render in its own
// randomisation of the pixel's sequence (PixelSampler::start with
// kPilotBatch) and not added to the image: a quarter of a pass. Why it
// stays unbiased: a roulette step is unbiased for any survival probability
// in (0, 1] that does not depend on the random number it is decided by,
// and the boost depends on the pilot alone, which is independent of every
// sample of the render. Taken from the render's own earlier samples
// instead, b would depend on points of the same stratified sequence as the
// roulette numbers it scales.
//
// The same darkness D = L_typical / I, unclamped, sets how many branches a
// pixel's paths split into at their first vertex (branchesFor):
//
//   K(D) = clamp(round(k · sqrt(D / 6)), k, 4k)
//
// with k the render's branch count (2 by default; k = 1 does not split).
// This is the weight window's splitting half, sized by the cost of error:
// a pixel's relative variance per branch grows about as 1/I (the darkest
// 8 % of the D65 box's pixels, D ≥ 32, held 43 % of its relMSE at the
// earlier rule), and the allocation that minimises relMSE at a fixed cost
// gives each pixel effort ∝ sqrt(variance / cost), so K ∝ 1/sqrt(I). The
// 6 and the cap at 4k are measured (docs/performance.md, "Branches by the
// square root of darkness"). Any branch count fixed per pixel keeps the
// estimator unbiased and each pixel's branches stratified together
// (PixelSampler::branch).

// A pixel's darkness depends only on its coordinates, the seed and the scene:
// I is the mean pilot value of its block and the eight around it, and the
// median is that of the positive pilot values on a fixed 32×32 grid of
// blocks over the whole image. So a crop renders bit for bit the pixels of
// the uncropped image, and a resumed or merged render those of the
// uninterrupted one.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/render/pixel_window.h"

namespace phosphor {

inline constexpr int kBoostedRouletteDepth = 3;  // the vertex roulette starts at, with the boost
inline constexpr double kMaxRouletteBoost = 8.0;
inline constexpr double kMaxDarkness = 1e6;  // a pixel whose pilot neighbourhood was black
inline constexpr double kBranchDarknessScale = 6.0;  // the darkness at which K(D) = k (the 6 above)
inline constexpr int kMaxBranchFactor = 4;  // K(D) ≤ 4k
inline constexpr int kRouletteGridSide = 32;  // the grid L_typical is taken from
inline constexpr double kTypicalOverMedian = 6.0;  // L_typical over the grid's median
inline constexpr std::uint32_t kPilotBatch = 0x9110u;  // the pilot's randomisation (PixelSampler::start)
inline constexpr int kPilotBlock = 2;  // pixels per side of a pilot sample's block

// The first-vertex branches K(D) of a pixel at darkness D when the render
// splits into `branches` (1: no splitting, and none added).
inline int branchesFor(double darkness, int branches) {
  if (branches <= 1) return branches;
  const double k = std::round(branches * std::sqrt(std::max(darkness, 0.0) / kBranchDarknessScale));
  return int(std::clamp(k, double(branches), double(kMaxBranchFactor) * branches));
}

// The roulette boost b of a pixel at darkness D (above).
inline double rouletteBoostFor(double darkness) { return std::min(darkness, kMaxRouletteBoost); }

struct PixelCoord {
  int x = 0, y = 0;
};

class RouletteBoost {
 public:
  // The boosts of `window`'s pixels in an image of imageWidth × imageHeight.
  RouletteBoost(const PixelWindow& window, int imageWidth, int imageHeight);

  // Where the pilot samples go: one at pilotPixel(b) for every block b of
  // pilotBlocks() (in block coordinates: the window's blocks and one more
  // around them, within the image) and of the grid.
  const PixelWindow& pilotBlocks() const { return blocks_; }
  const std::vector<PixelCoord>& gridBlocks() const { return grid_; }
  static PixelCoord pilotPixel(PixelCoord block) { return {block.x * kPilotBlock, block.y * kPilotBlock}; }
  // The pilot's values (any non-negative brightness: the sum of a sample's
  // sensor channels), then finish() turns them into darknesses.
  void setPilot(PixelCoord block, double value) { pilot_[blockIndex(block.x, block.y)] = value; }
  void setGridPilot(std::size_t i, double value) { gridValue_[i] = value; }
  void finish();

  // A pixel's darkness D = L_typical / I, in [1, kMaxDarkness]; 1 where
  // the whole pilot was black.
  double darkness(int x, int y) const {
    return darkness_[std::size_t(y - window_.y0) * std::size_t(window_.width()) + std::size_t(x - window_.x0)];
  }
  double typicalPixel() const { return typical_; }

 private:
  std::size_t blockIndex(int bx, int by) const {
    return std::size_t(by - blocks_.y0) * std::size_t(blocks_.width()) + std::size_t(bx - blocks_.x0);
  }

  PixelWindow window_, blocks_;
  std::vector<double> pilot_;
  std::vector<PixelCoord> grid_;
  std::vector<double> gridValue_;
  std::vector<double> darkness_;
  double typical_ = 0.0;
};

}  // namespace phosphor
