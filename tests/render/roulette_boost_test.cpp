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

// A pilot with bright and dark regions, zeros and a NaN.
double pilotValue(int x, int y) {
  if (x == 40 && y == 30) return std::numeric_limits<double>::quiet_NaN();
  if (x > 60) return 0.0;
  return 1.0 + 0.1 * ((x * 7 + y * 13) % 11) + (y > 40 ? 20.0 : 0.0);
}

void fill(RouletteBoost& b) {
  const PixelWindow& p = b.pilotWindow();
  for (int y = p.y0; y < p.y1; ++y)
    for (int x = p.x0; x < p.x1; ++x) b.setPilot(x, y, pilotValue(x, y));
  for (std::size_t i = 0; i < b.gridPixels().size(); ++i)
    b.setGridPilot(i, pilotValue(b.gridPixels()[i].x, b.gridPixels()[i].y));
  b.finish();
}

TEST(RouletteBoost, ACropHasTheWholeImagesBoosts) {
  RouletteBoost whole({0, 0, 100, 60}, 100, 60), crop({37, 21, 71, 49}, 100, 60);
  EXPECT_EQ(crop.pilotWindow(), (PixelWindow{36, 20, 72, 50}));  // a pixel's border, within the image
  EXPECT_EQ(whole.pilotWindow(), (PixelWindow{0, 0, 100, 60}));
  ASSERT_EQ(whole.gridPixels().size(), std::size_t(kRouletteGridSide * kRouletteGridSide));
  for (std::size_t i = 0; i < whole.gridPixels().size(); ++i) {
    EXPECT_EQ(whole.gridPixels()[i].x, crop.gridPixels()[i].x);
    EXPECT_EQ(whole.gridPixels()[i].y, crop.gridPixels()[i].y);
  }
  fill(whole);
  fill(crop);
  EXPECT_GT(whole.typicalPixel(), 0.0);
  EXPECT_EQ(whole.typicalPixel(), crop.typicalPixel());
  int boosted = 0;
  for (int y = 21; y < 49; ++y)
    for (int x = 37; x < 71; ++x) {
      EXPECT_EQ(crop.at(x, y), whole.at(x, y)) << x << ", " << y;
      boosted += whole.at(x, y) > 1.0;
    }
  EXPECT_GT(boosted, 0);  // the comparison covers boosted pixels too
}

TEST(RouletteBoost, IsTheTypicalPixelOverTheNeighbourhoodsMeanClamped) {
  // 4×4 pixels, every one on the grid. Pilot: 1 everywhere, 2 in the
  // bottom row, 0 in the right column.
  RouletteBoost b({0, 0, 4, 4}, 4, 4);
  ASSERT_EQ(b.gridPixels().size(), 16u);
  auto value = [](int x, int y) { return x == 3 ? 0.0 : y == 3 ? 2.0 : 1.0; };
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) b.setPilot(x, y, value(x, y));
  for (std::size_t i = 0; i < 16; ++i) b.setGridPilot(i, value(b.gridPixels()[i].x, b.gridPixels()[i].y));
  b.finish();
  // Positive grid values: nine 1s and three 2s; the median (the 7th of 12) is 1.
  EXPECT_EQ(b.typicalPixel(), kTypicalOverMedian * 1.0);
  EXPECT_DOUBLE_EQ(b.at(0, 0), std::clamp(kTypicalOverMedian / 1.0, 1.0, kMaxRouletteBoost));
  // (1, 2): its neighbourhood holds six 1s and three 2s.
  EXPECT_DOUBLE_EQ(b.at(1, 2), std::clamp(kTypicalOverMedian / (12.0 / 9.0), 1.0, kMaxRouletteBoost));
  // (3, 0): four of its six neighbours are dark, mean 2/6.
  EXPECT_DOUBLE_EQ(b.at(3, 0), kMaxRouletteBoost);

  RouletteBoost dark({0, 0, 4, 4}, 4, 4);
  dark.finish();  // an all-black pilot: no boost anywhere
  EXPECT_EQ(dark.typicalPixel(), 0.0);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(dark.at(x, y), 1.0);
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
// keeps the survival at its 0.95 cap.
class BoostedRouletteFurnace : public ::testing::TestWithParam<double> {};

TEST_P(BoostedRouletteFurnace, KeepsTheFurnaceRadiance) {
  const double albedo = 0.7, scale = 0.01;
  SpectrumTable d65 = catalog().loadSpectrum("D65");
  Scene scene(furnaceScene(d65, albedo, scale), catalog());
  WavelengthDistribution hero{UniformWavelengths(scene.sensor().minLambda(), scene.sensor().maxLambda())};
  PathSettings settings;
  settings.maxDepth = 200;
  settings.russianRouletteDepth = kBoostedRouletteDepth;
  PathTracer tracer(scene, settings);
  PathScratch scratch = tracer.makeScratch();
  scratch.rouletteBoost = GetParam();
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
  EXPECT_LT(std::abs(zScore(y, expected)), kZTestSigmas) << "boost " << GetParam() << ": " << describe(y, expected);
}

INSTANTIATE_TEST_SUITE_P(Boosts, BoostedRouletteFurnace, ::testing::Values(0.05, 1.0, 4.0, 1e6));

}  // namespace
}  // namespace phosphor::test
