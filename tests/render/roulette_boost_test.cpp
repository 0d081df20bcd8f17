// Roulette weighted by the pixel's brightness (integrators/path/roulette_boost.h):
// the boosts from a pilot, their independence of the window, and the
// roulette's unbiasedness for any boost (z-tests at test::kZTestSigmas
// standard errors against the furnace's closed form, fixed seeds).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "integrators/path/path_tracer.h"
#include "integrators/path/roulette_boost.h"
#include "integrators/spectral_estimate.h"
#include "render/render_test_scenes.h"
#include "spectral/colorimetry.h"
#include "spectral/spectrum_integral.h"
#include "support/z_test.h"

namespace phosphor::test {
namespace {

// A pilot with bright and dark regions, zeros and a NaN, by block.
double pilotValue(PixelCoord b) {
  if (b.x == 20 && b.y == 15) return std::numeric_limits<double>::quiet_NaN();
  if (b.x > 30) return 0.0;
  return 1.0 + 0.1 * ((b.x * 7 + b.y * 13) % 11) + (b.y > 20 ? 20.0 : 0.0);
}

void fill(RouletteBoost& r) {
  const PixelWindow& b = r.pilotBlocks();
  for (int y = b.y0; y < b.y1; ++y)
    for (int x = b.x0; x < b.x1; ++x) r.setPilot({x, y}, pilotValue({x, y}));
  for (std::size_t i = 0; i < r.gridBlocks().size(); ++i) r.setGridPilot(i, pilotValue(r.gridBlocks()[i]));
  r.finish();
}

TEST(RouletteBoost, ACropHasTheWholeImagesBoosts) {
  // 100×60 pixels: 50×30 blocks of 2×2. The crop [37, 71) × [21, 49)
  // covers blocks [18, 36) × [10, 25); one more around them.
  RouletteBoost whole({0, 0, 100, 60}, 100, 60), crop({37, 21, 71, 49}, 100, 60);
  EXPECT_EQ(crop.pilotBlocks(), (PixelWindow{17, 9, 37, 26}));
  EXPECT_EQ(whole.pilotBlocks(), (PixelWindow{0, 0, 50, 30}));
  ASSERT_EQ(whole.gridBlocks().size(), std::size_t(kRouletteGridSide * 30));  // 32 × 30: fewer rows than 32
  ASSERT_EQ(crop.gridBlocks().size(), whole.gridBlocks().size());
  for (std::size_t i = 0; i < whole.gridBlocks().size(); ++i) {
    EXPECT_EQ(whole.gridBlocks()[i].x, crop.gridBlocks()[i].x);
    EXPECT_EQ(whole.gridBlocks()[i].y, crop.gridBlocks()[i].y);
  }
  fill(whole);
  fill(crop);
  EXPECT_GT(whole.typicalPixel(), 0.0);
  EXPECT_EQ(whole.typicalPixel(), crop.typicalPixel());
  int boosted = 0;
  for (int y = 21; y < 49; ++y)
    for (int x = 37; x < 71; ++x) {
      EXPECT_EQ(crop.darkness(x, y), whole.darkness(x, y)) << x << ", " << y;
      boosted += whole.darkness(x, y) > 1.0;
    }
  EXPECT_GT(boosted, 0);  // the comparison covers boosted pixels too
}

TEST(RouletteBoost, DarknessIsTheTypicalPixelOverTheNeighbourhoodsMean) {
  // 8×8 pixels, 4×4 blocks, every block on the grid. Pilot: 1 everywhere,
  // 2 in the bottom row of blocks, 0 in the right column.
  RouletteBoost r({0, 0, 8, 8}, 8, 8);
  ASSERT_EQ(r.gridBlocks().size(), 16u);
  EXPECT_EQ(RouletteBoost::pilotPixel({3, 1}).x, 6);
  EXPECT_EQ(RouletteBoost::pilotPixel({3, 1}).y, 2);
  auto value = [](PixelCoord b) { return b.x == 3 ? 0.0 : b.y == 3 ? 2.0 : 1.0; };
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) r.setPilot({x, y}, value({x, y}));
  for (std::size_t i = 0; i < 16; ++i) r.setGridPilot(i, value(r.gridBlocks()[i]));
  r.finish();
  // Positive grid values: nine 1s and three 2s; the median (the 7th of 12) is 1.
  EXPECT_EQ(r.typicalPixel(), kTypicalOverMedian * 1.0);
  // Pixel (1, 1) is in block (0, 0), whose neighbourhood is four 1s.
  EXPECT_DOUBLE_EQ(r.darkness(1, 1), kTypicalOverMedian / 1.0);
  // Pixel (3, 4), block (1, 2): six 1s and three 2s around it.
  EXPECT_DOUBLE_EQ(r.darkness(3, 4), kTypicalOverMedian / (12.0 / 9.0));
  // Pixel (7, 0), block (3, 0): two 1s and two dark blocks, mean 1/2.
  EXPECT_DOUBLE_EQ(r.darkness(7, 0), kTypicalOverMedian / 0.5);

  // 12×12 pixels, 6×6 blocks, black from block column 4 on: the blocks of
  // column 5 see only black around them, the largest darkness.
  RouletteBoost black({0, 0, 12, 12}, 12, 12);
  auto half = [](PixelCoord b) { return b.x >= 4 ? 0.0 : 1.0; };
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 6; ++x) black.setPilot({x, y}, half({x, y}));
  for (std::size_t i = 0; i < black.gridBlocks().size(); ++i) black.setGridPilot(i, half(black.gridBlocks()[i]));
  black.finish();
  EXPECT_EQ(black.darkness(11, 5), kMaxDarkness);
  EXPECT_DOUBLE_EQ(black.darkness(9, 5), kTypicalOverMedian / (3.0 / 9.0));  // block 4: one column of 1s

  RouletteBoost dark({0, 0, 8, 8}, 8, 8);
  dark.finish();  // an all-black pilot: no boost anywhere
  EXPECT_EQ(dark.typicalPixel(), 0.0);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_EQ(dark.darkness(x, y), 1.0);
}

// K(D) = clamp(round(k · sqrt(D / 6)), k, 4k): the roulette's boost stops
// at 8, the branches keep growing with the darkness.
TEST(RouletteBoost, BranchesGrowAsTheSquareRootOfDarkness) {
  EXPECT_EQ(branchesFor(1.0, 2), 2);
  EXPECT_EQ(branchesFor(kBranchDarknessScale, 2), 2);
  EXPECT_EQ(branchesFor(9.0, 2), 2);    // 2 · sqrt(1.5) = 2.45
  EXPECT_EQ(branchesFor(9.5, 2), 3);    // 2.52
  EXPECT_EQ(branchesFor(24.0, 2), 4);   // 4
  EXPECT_EQ(branchesFor(54.0, 2), 6);   // 6
  EXPECT_EQ(branchesFor(96.0, 2), 8);   // 8, the cap
  EXPECT_EQ(branchesFor(kMaxDarkness, 2), 8);
  EXPECT_EQ(branchesFor(kMaxDarkness, 5), 20);
  EXPECT_EQ(branchesFor(0.0, 3), 3);    // never fewer than the render's
  EXPECT_EQ(branchesFor(kMaxDarkness, 1), 1);  // --branches 1 does not split
  EXPECT_EQ(rouletteBoostFor(1.0), 1.0);
  EXPECT_EQ(rouletteBoostFor(5.0), 5.0);
  EXPECT_EQ(rouletteBoostFor(kMaxDarkness), kMaxRouletteBoost);
}

// The pilot's randomisation is not the render's: its points are none of a
// pixel's first samples' (were it sample 0, the boost would depend on the
// roulette numbers it scales).
TEST(RouletteBoost, ThePilotIsNotOneOfTheRendersSamples) {
  PixelSampler pilot(5), render(5);
  for (int x = 0; x < 4; ++x) {
    pilot.start(x, 2, 0, kPilotBatch);
    Vec2 p = pilot.next2D(), q = pilot.next2D();
    for (std::uint32_t s = 0; s < 256; ++s) {
      render.start(x, 2, s);
      Vec2 a = render.next2D(), c = render.next2D();
      EXPECT_FALSE(a == p && c == q) << "pixel " << x << " sample " << s;
    }
  }
}

// Roulette stays unbiased for any boost: in the furnace every bounce
// carries light, so a wrong survival weight moves the mean at once. Boosts
// from one that ends nearly every path at the third vertex to one that
// keeps the survival at its 0.95 cap; from darkness 9.5 on the first
// vertex splits into more than two branches (3 at 12, 5 at 40, 8 at the
// largest), and the light sample's MIS weight there counts them.
class BoostedRouletteFurnace : public ::testing::TestWithParam<double> {};

TEST_P(BoostedRouletteFurnace, KeepsTheFurnaceRadiance) {
  const double albedo = 0.7, scale = 0.01;
  SpectrumTable d65 = catalog().loadSpectrum("D65");
  Scene scene(furnaceScene(d65, albedo, scale), catalog());
  WavelengthDistribution hero{UniformWavelengths(scene.sensor().minLambda(), scene.sensor().maxLambda())};
  PathSettings settings;
  settings.maxDepth = 200;
  settings.russianRouletteDepth = kBoostedRouletteDepth;
  settings.rouletteWeight = RouletteWeight::kLaneMean;
  PathTracer tracer(scene, settings);
  PathScratch scratch = tracer.makeScratch();
  scratch.pixelDarkness = GetParam();  // the boost min(D, 8) and K(D) branches
  PathStats stats;
  PixelSampler sampler(17);
  auto weights = std::make_unique<SensorLaneWeights>();
  double values[kMaxSensorChannels];
  MeanEstimate y;
  for (std::uint32_t s = 0; s < 8; ++s)
    for (int py = 0; py < 48; ++py)
      for (int px = 0; px < 48; ++px) {
        sampler.start(px, py, s);
        Vec2 pixel = sampler.next2D();
        Vec2 lens = sampler.next2D();
        WavelengthSample lambda = hero.sampleTuple(sampler.next1D());
        CameraRay ray = scene.camera().generateRay(px + pixel.x, py + pixel.y, lens);
        LaneSpectrum r = tracer.trace(ray, lambda, sampler, scratch, stats);
        weights->set(scene.sensor(), lambda, 1.0);
        weights->apply(r, values);
        y.add(values[1]);
      }
  EXPECT_EQ(stats.nonFinite, 0u);
  double expected = kKm * scale * integrateProduct(d65, scene.sensor().channels()[1].response) / (1.0 - albedo);
  EXPECT_LT(std::abs(zScore(y, expected)), kZTestSigmas) << "darkness " << GetParam() << ": " << describe(y, expected);
}

INSTANTIATE_TEST_SUITE_P(Boosts, BoostedRouletteFurnace, ::testing::Values(0.05, 1.0, kMaxRouletteBoost, 12.0, 40.0, kMaxDarkness));

}  // namespace
}  // namespace phosphor::test
