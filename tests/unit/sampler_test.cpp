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

}  // namespace
}  // namespace phosphor
