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
    discardBlock();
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
    discardBlock();
  }
  std::uint32_t pairsUsed() const { return pair_; }

  // A 2D point in [0, 1)²; consumes one dimension pair.
  Vec2 next2D() {
    const std::uint32_t k = nextInBlock();
    return {toUnitFloat(block_.x[k]), toUnitFloat(block_.y[k])};
  }
  // A value in [0, 1); consumes a whole pair (keeps stratification simple).
  double next1D() { return static_cast<double>(block_.x[nextInBlock()]) * 0x1.0p-32; }

  // Pairs first .. first + kPairBlock - 1 of the sample with this pixel key
  // and bit-reversed index, as 32-bit coordinates (a point is their top
  // bits). With AVX2 where the processor has it, else (or if `baseline`,
  // for tests) in baseline x86-64 instructions: the same integers either way.
  static constexpr std::uint32_t kPairBlock = 8;
  struct PairBlock {
    alignas(32) std::uint32_t x[kPairBlock];
    alignas(32) std::uint32_t y[kPairBlock];
  };
  static void scramblePairs(std::uint32_t pixelKey, std::uint32_t reversedIndex, std::uint32_t first,
                            PairBlock& out, bool baseline = false);

  static std::uint32_t hash(std::uint32_t x);
  static std::uint32_t reverseBits(std::uint32_t x) {
    x = __builtin_bswap32(x);  // the byte swap does the first two of five swap stages
    x = ((x & 0x0f0f0f0fu) << 4) | ((x & 0xf0f0f0f0u) >> 4);
    x = ((x & 0x33333333u) << 2) | ((x & 0xccccccccu) >> 2);
    return ((x & 0x55555555u) << 1) | ((x & 0xaaaaaaaau) >> 1);
  }

 private:
  static float toUnitFloat(std::uint32_t x) {
    return static_cast<float>(x >> 8) * 0x1.0p-24f;  // exactly representable, < 1
  }
  // The current pair's place in block_, scrambling the next block first if
  // the pair is not in this one.
  std::uint32_t nextInBlock() {
    if (pair_ - blockFirst_ >= kPairBlock) {  // unsigned: also below blockFirst_
      scramblePairs(pixelKey_, reversedIndex_, pair_, block_);
      blockFirst_ = pair_;
    }
    return pair_++ - blockFirst_;
  }
  void discardBlock() { blockFirst_ = pair_ - kPairBlock; }

  std::uint32_t seed_;
  // The sample index enters every scramble bit-reversed: reversed once here.
  std::uint32_t pixelKey_ = 0, reversedIndex_ = 0, pair_ = 0;
  std::uint32_t sampleKey_ = 0, index_ = 0;  // the sample's own key and index, for branch()
  // Pairs blockFirst_ .. blockFirst_ + kPairBlock - 1 of the current key and index.
  std::uint32_t blockFirst_ = 0u - kPairBlock;
  PairBlock block_;
};

}  // namespace phosphor
