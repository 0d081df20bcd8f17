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
  for (int pair = 0; pair < 6; ++pair) {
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

}  // namespace
}  // namespace phosphor
