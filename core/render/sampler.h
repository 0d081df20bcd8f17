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
    sampleKey_ = pixelKey_;
    index_ = index;
    reversedIndex_ = reverseBits(index);
    pair_ = 0;
  }
  // The same in one of several independent randomisations of the pixel's
  // sequence: each `batch` has its own scrambling keys (and so its own
  // shuffle), so the means of different batches are independent while each
  // batch's samples stay stratified among themselves. Batches give honest
  // standard errors for quasi-random samples (integrators/irradiance/).
  void start(int x, int y, std::uint32_t index, std::uint32_t batch) {
    start(x, y, index);
    pixelKey_ = sampleKey_ = hash(pixelKey_ ^ hash(batch * 0x9e3779b9u + 0x2545f491u));
  }

  // Path splitting: branch b of k continues the current sample from pair
  // `pair` on as sample index·k + b of the same sequence. The branches of a
  // pixel's N samples are then N·k stratified points in every later pair,
  // and each branch alone is uniform (its dimensions are those of a valid
  // sample). The pairs before `pair` keep the sample's own index. Past
  // 2^32 the sub-index's high bits choose another scramble, so a sample
  // index beyond 2^32 / k does not repeat an earlier sample's branches.
  void branch(std::uint32_t pair, std::uint32_t b, std::uint32_t k) {
    const std::uint64_t sub = std::uint64_t(index_) * k + b;
    pair_ = pair;
    reversedIndex_ = reverseBits(static_cast<std::uint32_t>(sub));
    const auto high = static_cast<std::uint32_t>(sub >> 32);
    pixelKey_ = high == 0 ? sampleKey_ : hash(sampleKey_ ^ hash(high * 0x85ebca6bu + 0x1b873593u));
  }
  std::uint32_t pairsUsed() const { return pair_; }

  // A 2D point in [0, 1)²; consumes one dimension pair.
  Vec2 next2D();
  // A value in [0, 1); consumes a whole pair (keeps stratification simple).
  double next1D();

  static std::uint32_t hash(std::uint32_t x);
  static std::uint32_t reverseBits(std::uint32_t x) {
    x = __builtin_bswap32(x);  // the byte swap does the first two of five swap stages
    x = ((x & 0x0f0f0f0fu) << 4) | ((x & 0xf0f0f0f0u) >> 4);
    x = ((x & 0x33333333u) << 2) | ((x & 0xccccccccu) >> 2);
    return ((x & 0x55555555u) << 1) | ((x & 0xaaaaaaaau) >> 1);
  }

 private:
  std::uint32_t pairKey();  // the next pair's scrambling key
  // The bit-reversed shuffled index of the current pair (see sampler.cpp).
  std::uint32_t reversedShuffle(std::uint32_t key) const;
  std::uint32_t seed_;
  // The sample index enters every scramble bit-reversed: reversed once here.
  std::uint32_t pixelKey_ = 0, reversedIndex_ = 0, pair_ = 0;
  std::uint32_t sampleKey_ = 0, index_ = 0;  // the sample's own key and index, for branch()
};

}  // namespace phosphor
