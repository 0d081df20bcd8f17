#pragma once
// The deterministic sampler: every value is a pure function of (seed, pixel,
// sample index, dimension), so an image is bit-identical whatever the thread
// count or tile order.
//
// Dimensions come in pairs. Each pair is the first two dimensions of the
// Sobol sequence, a (0,2)-sequence, with the sample index shuffled and both
// coordinates nested-uniform (Owen) scrambled by hashing, seeded per pixel
// and per pair: the "padded" construction of B. Burley, "Practical
// Hash-based Owen Scrambling", JCGT 9(4), 2020. Every pair is stratified in
// 2D over a pixel's samples; different pairs are decorrelated.

#include <cstdint>

#include "core/math.h"

namespace phosphor {

class PixelSampler {
 public:
  explicit PixelSampler(std::uint32_t seed) : seed_(seed) {}

  // Starts sample `index` of a pixel; the dimension counter restarts at 0.
  void start(int x, int y, std::uint32_t index) {
    pixelKey_ = hash(seed_ ^ hash(static_cast<std::uint32_t>(x) ^ hash(static_cast<std::uint32_t>(y))));
    index_ = index;
    pair_ = 0;
  }

  // A 2D point in [0, 1)²; consumes one dimension pair.
  Vec2 next2D();
  // A value in [0, 1); consumes a whole pair (keeps stratification simple).
  double next1D();

  static std::uint32_t hash(std::uint32_t x);

 private:
  std::uint32_t pairKey();  // the next pair's scrambling key
  std::uint32_t seed_;
  std::uint32_t pixelKey_ = 0, index_ = 0, pair_ = 0;
};

}  // namespace phosphor
