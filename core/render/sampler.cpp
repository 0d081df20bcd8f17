#include "sampler.h"

#include <cstring>

#include "owen_scramble.h"
#include "spectral/cpu_features.h"

namespace phosphor {

std::uint32_t PixelSampler::hash(std::uint32_t x) { return owen::lowbias32(x); }

namespace {

// One vector of kPairBlock 32-bit lanes: 256 bits, an AVX2 register, or two
// SSE2 ones in the baseline build.
using PairLanes = std::uint32_t __attribute__((vector_size(4 * PixelSampler::kPairBlock)));

// The salts of the pairs a path uses (about 20 per sample), looked up: the
// two multiplications of their hash come first in the scramble's chain.
struct PairSalts {
  static constexpr std::uint32_t kCount = 256;
  alignas(32) std::uint32_t salt[kCount] = {};
  constexpr PairSalts() {
    for (std::uint32_t p = 0; p < kCount; ++p) salt[p] = owen::pairSalt(p);
  }
};
constexpr PairSalts kPairSalts;

[[gnu::always_inline]] inline void scrambleBlock(std::uint32_t pixelKey, std::uint32_t reversedIndex,
                                                 std::uint32_t first, PixelSampler::PairBlock& out) {
  PairLanes salt;
  if (first <= PairSalts::kCount - PixelSampler::kPairBlock) {
    std::memcpy(&salt, kPairSalts.salt + first, sizeof salt);
  } else {
    PairLanes pair{0, 1, 2, 3, 4, 5, 6, 7};
    static_assert(PixelSampler::kPairBlock == 8, "the lane initialiser above lists the block's pairs");
    salt = owen::pairSalt(PairLanes(pair + first));
  }
  const PairLanes key = PairLanes{} + pixelKey, index = PairLanes{} + reversedIndex;
  PairLanes x, y;
  owen::scrambledPair(key, index, salt, x, y);
  std::memcpy(out.x, &x, sizeof x);
  std::memcpy(out.y, &y, sizeof y);
}

[[gnu::target("avx2")]] void scrambleBlockAvx2(std::uint32_t pixelKey, std::uint32_t reversedIndex,
                                               std::uint32_t first, PixelSampler::PairBlock& out) {
  scrambleBlock(pixelKey, reversedIndex, first, out);
}

void scrambleBlockBaseline(std::uint32_t pixelKey, std::uint32_t reversedIndex, std::uint32_t first,
                           PixelSampler::PairBlock& out) {
  scrambleBlock(pixelKey, reversedIndex, first, out);
}

}  // namespace

void PixelSampler::scramblePairs(std::uint32_t pixelKey, std::uint32_t reversedIndex, std::uint32_t first,
                                 PairBlock& out, bool baseline) {
  static const bool avx2 = cpuHasAvx2();
  if (avx2 && !baseline)
    scrambleBlockAvx2(pixelKey, reversedIndex, first, out);
  else
    scrambleBlockBaseline(pixelKey, reversedIndex, first, out);
}

}  // namespace phosphor
