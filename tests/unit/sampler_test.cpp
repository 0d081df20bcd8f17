// The sampler: deterministic in (seed, pixel, index, dimension), values in
// [0, 1), and every dimension pair a (0,2)-sequence over a pixel's samples:
// for 2^m samples, each elementary interval of area 2^-m holds exactly one.

#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "core/render/sampler.h"

namespace phosphor {
namespace {

TEST(PixelSampler, IsAPureFunctionOfItsKey) {
  PixelSampler a(7), b(7);
  a.start(3, 4, 11);
  Vec2 first = a.next2D();
  double second = a.next1D();
  b.start(100, 100, 0);  // other work in between does not matter
  b.next2D();
  b.start(3, 4, 11);
  EXPECT_EQ(b.next2D(), first);
  EXPECT_EQ(b.next1D(), second);
  PixelSampler c(8);
  c.start(3, 4, 11);
  EXPECT_NE(c.next2D(), first);  // the seed matters
}

TEST(PixelSampler, EveryPairIsA02Sequence) {
  const int m = 8, n = 1 << m;
  PixelSampler s(1);
  for (int pair = 0; pair < 20; ++pair) {  // across the blocks of kPairBlock pairs
    std::vector<Vec2> points;
    for (int i = 0; i < n; ++i) {
      s.start(5, 9, static_cast<std::uint32_t>(i));
      for (int skip = 0; skip < pair; ++skip) s.next2D();
      Vec2 p = s.next2D();
      ASSERT_GE(p.x, 0.0f);
      ASSERT_LT(p.x, 1.0f);
      ASSERT_GE(p.y, 0.0f);
      ASSERT_LT(p.y, 1.0f);
      points.push_back(p);
    }
    for (int a = 0; a <= m; ++a) {
      int cx = 1 << a, cy = 1 << (m - a);
      std::set<int> cells;
      for (const Vec2& p : points) cells.insert(int(p.x * cx) * cy + int(p.y * cy));
      EXPECT_EQ(cells.size(), std::size_t(n)) << "pair " << pair << ", intervals " << cx << "x" << cy;
    }
  }
}

TEST(PixelSampler, PixelsAndPairsAreDecorrelated) {
  // The same sample index in two pixels, or two pairs of one pixel, give
  // different points.
  PixelSampler s(3);
  s.start(0, 0, 5);
  Vec2 a = s.next2D(), b = s.next2D();
  s.start(1, 0, 5);
  Vec2 c = s.next2D();
  EXPECT_NE(a, b);
  EXPECT_NE(a, c);
}

// Path splitting (PathTracer, "Splitting"): branch b of k continues sample
// i as sample i·k + b from the split pair on, and keeps sample i's own
// points before it.
TEST(PixelSampler, ABranchContinuesAsTheSampleOfItsSubIndex) {
  PixelSampler s(4), plain(4);
  const std::uint32_t i = 13, k = 3, b = 2, pair = 2;
  s.start(6, 1, i);
  plain.start(6, 1, i);
  EXPECT_EQ(s.next2D(), plain.next2D());
  EXPECT_EQ(s.next2D(), plain.next2D());
  ASSERT_EQ(s.pairsUsed(), pair);
  s.next2D();  // what the branch's dimensions replace
  s.branch(pair, b, k);
  plain.start(6, 1, i * k + b);
  for (std::uint32_t skip = 0; skip < pair; ++skip) plain.next2D();
  EXPECT_EQ(s.next2D(), plain.next2D());
  EXPECT_EQ(s.next1D(), plain.next1D());
}

// Sample indices past 2^32 / k do not wrap onto earlier samples' branches.
TEST(PixelSampler, BranchesOfLateSamplesDoNotRepeatEarlyOnes) {
  PixelSampler s(4);
  const std::uint32_t k = 2, early = 5, late = early + (1u << 31);  // late·k + b ≡ early·k + b (mod 2^32)
  s.start(1, 1, early);
  s.branch(0, 1, k);
  Vec2 a = s.next2D();
  s.start(1, 1, late);
  s.branch(0, 1, k);
  EXPECT_NE(s.next2D(), a);
}

// So the k branches of N samples are N·k points of one (0,2)-sequence in
// every later pair: for N·k = 2^m each elementary interval holds exactly
// one, and no branch repeats another's point.
TEST(PixelSampler, TheBranchesOfAPixelsSamplesAreStratifiedTogether) {
  const int m = 8, k = 2, n = (1 << m) / k;
  PixelSampler s(9);
  std::vector<Vec2> points;
  for (int i = 0; i < n; ++i) {
    s.start(2, 3, static_cast<std::uint32_t>(i));
    s.next2D();
    std::uint32_t pair = s.pairsUsed();
    for (int b = 0; b < k; ++b) {
      s.branch(pair, std::uint32_t(b), std::uint32_t(k));
      points.push_back(s.next2D());
    }
  }
  for (int a = 0; a <= m; ++a) {
    int cx = 1 << a, cy = 1 << (m - a);
    std::set<int> cells;
    for (const Vec2& p : points) cells.insert(int(p.x * cx) * cy + int(p.y * cy));
    EXPECT_EQ(cells.size(), points.size()) << "intervals " << cx << "x" << cy;
  }
}

// The sampler scrambles its pairs a block at a time in vector lanes
// (owen_scramble.h). The reference here is the construction written out a
// pair at a time: Sobol dimension 1 from its direction numbers, bit
// reversal bit by bit. The vector code takes dimension 1 by a superset sum
// and reverses in swap stages, so the two share only the hash constants.
namespace reference {
std::uint32_t hash(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  return x ^ (x >> 16);
}
std::uint32_t laineKarras(std::uint32_t x, std::uint32_t seed) {
  x += seed;
  for (std::uint32_t m : {0x6c50b47cu, 0xb82f1e52u, 0xc7afe638u, 0x8d22f6e6u}) x ^= x * m;
  return x;
}
std::uint32_t reverse(std::uint32_t x) {
  std::uint32_t r = 0;
  for (int b = 0; b < 32; ++b) r |= ((x >> b) & 1u) << (31 - b);
  return r;
}
std::uint32_t sobolSecond(std::uint32_t index) {  // direction numbers v_0 = 2^31, v_{k+1} = v_k ^ (v_k >> 1)
  std::uint32_t r = 0, v = 1u << 31;
  for (int bit = 0; bit < 32; ++bit, v ^= v >> 1)
    if (index & (1u << bit)) r ^= v;
  return r;
}
// Owen scrambling of a Sobol coordinate c: reverse(laineKarras(reverse(c))).
std::uint32_t owen(std::uint32_t c, std::uint32_t key) { return reverse(laineKarras(reverse(c), key)); }
void pair(std::uint32_t pixelKey, std::uint32_t index, std::uint32_t pair, std::uint32_t& x, std::uint32_t& y) {
  std::uint32_t key = hash(pixelKey ^ hash(pair * 0x9e3779b9u + 0x632be5abu));
  std::uint32_t shuffled = owen(index, key);
  x = owen(reverse(shuffled), hash(key ^ 0xa511e9b3u));  // Sobol dimension 0 is the reversed index
  y = owen(sobolSecond(shuffled), hash(key ^ 0x63d83595u));
}
}  // namespace reference

TEST(PixelSampler, BlocksOfPairsEqualTheConstructionPairByPair) {
  std::uint32_t state = 12345;
  auto next = [&] { return state = reference::hash(state + 0x9e3779b9u); };
  for (bool baseline : {false, true}) {
    for (int trial = 0; trial < 2000; ++trial) {
      const std::uint32_t pixelKey = next(), index = trial < 1000 ? std::uint32_t(trial) : next();
      const std::uint32_t first = trial % 3 == 0 ? 250 + std::uint32_t(trial % 16) : next() % 64;
      PixelSampler::PairBlock block;
      PixelSampler::scramblePairs(pixelKey, PixelSampler::reverseBits(index), first, block, baseline);
      for (std::uint32_t k = 0; k < PixelSampler::kPairBlock; ++k) {
        std::uint32_t x, y;
        reference::pair(pixelKey, index, first + k, x, y);
        ASSERT_EQ(block.x[k], x) << (baseline ? "baseline" : "dispatched") << ", pair " << first + k;
        ASSERT_EQ(block.y[k], y) << (baseline ? "baseline" : "dispatched") << ", pair " << first + k;
      }
    }
  }
}

// What next2D and next1D return, across block boundaries and branches, is
// the reference construction's point of the pair they consume.
TEST(PixelSampler, PointsAreThePairsOfTheirSampleAndBranch) {
  const std::uint32_t seed = 21, px = 7, py = 3, index = 41, k = 2;
  const std::uint32_t pixelKey = reference::hash(seed ^ reference::hash(px ^ reference::hash(py)));
  auto expected2D = [&](std::uint32_t i, std::uint32_t pair) {
    std::uint32_t x, y;
    reference::pair(pixelKey, i, pair, x, y);
    return Vec2(float(x >> 8) * 0x1.0p-24f, float(y >> 8) * 0x1.0p-24f);
  };
  PixelSampler s(seed);
  s.start(int(px), int(py), index);
  for (std::uint32_t pair = 0; pair < 11; ++pair) {
    if (pair % 4 == 3) {
      std::uint32_t x, y;
      reference::pair(pixelKey, index, pair, x, y);
      ASSERT_EQ(s.next1D(), double(x) * 0x1.0p-32) << "pair " << pair;
    } else {
      ASSERT_EQ(s.next2D(), expected2D(index, pair)) << "pair " << pair;
    }
  }
  for (std::uint32_t b = 0; b < k; ++b) {
    s.branch(5, b, k);  // back into the block it had scrambled for the sample itself
    for (std::uint32_t pair = 5; pair < 23; ++pair)
      ASSERT_EQ(s.next2D(), expected2D(index * k + b, pair)) << "branch " << b << ", pair " << pair;
  }
}

}  // namespace
}  // namespace phosphor
