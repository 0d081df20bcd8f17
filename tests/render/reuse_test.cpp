// Path reuse (DESIGN.md §4) against closed forms and against the path
// tracer.
//
// Statistics. Reuse correlates the pixels of a block (they share samples
// and a wavelength tuple). The tests therefore average the per-pixel
// difference over cells of 8 × 8 pixels (B ≤ 4), treat the cell means as
// the samples of the z-test, and use |z| < kComparisonZ (4.5) per region
// and channel, as the sampler comparisons do. Correlation between adjacent
// cells comes only from blocks straddling their border (for B = 3, one
// row or column of blocks in three), which the margin absorbs.

#include <gtest/gtest.h>

#include <oneapi/tbb/global_control.h>

#include <cmath>

#include "core/scene/scene_parser.h"
#include "integrators/reuse/reuse_block.h"
#include "integrators/reuse/reuse_integrator.h"
#include "integrators/wavelength_samplers.h"
#include "render/render_test_scenes.h"
#include "spectral/colorimetry.h"
#include "spectral/spectrum_integral.h"
#include "support/z_test.h"

namespace phosphor::test {
namespace {

constexpr int kCell = 8;

RenderOutcome renderReuse(const Scene& scene, const WavelengthDistribution& w, int block, int spp,
                          std::uint32_t seed, int maxDepth) {
  PathRenderOptions o;
  o.budget.samplesPerPixel = spp;
  o.path.maxDepth = maxDepth;
  o.seed = seed;
  return renderWithReuse(scene, w, o, ReuseSettings{block});
}

// With `sameAsReuse`, unsplit and with roulette as path reuse has it, on
// the throughput alone, so that a block of one is this tracer; without,
// the path integrator's defaults: roulette weighted by the pixel's
// brightness and two branches, three in the darkest pixels (an
// independent check of their expectation).
Film renderPath(const Scene& scene, const WavelengthDistribution& w, int spp, std::uint32_t seed, int maxDepth,
                bool sameAsReuse = false) {
  PathRenderOptions o;
  o.budget.samplesPerPixel = spp;
  o.path.maxDepth = maxDepth;
  if (sameAsReuse) {
    o.path.firstVertexBranches = 1;
    o.path.rouletteByPixel = false;
  }
  o.seed = seed;
  return renderPathTraced(scene, w, o).film;
}

// Cell means of channel c of a (− b, when given) over [x0, x1) × [y0, y1).
MeanEstimate cellMeans(const Film& a, const Film* b, std::size_t c, int x0, int y0, int x1, int y1) {
  MeanEstimate cells;
  for (int cy = y0; cy < y1; cy += kCell)
    for (int cx = x0; cx < x1; cx += kCell) {
      double sum = 0.0;
      int n = 0;
      for (int y = cy; y < std::min(cy + kCell, y1); ++y)
        for (int x = cx; x < std::min(cx + kCell, x1); ++x, ++n)
          sum += a.mean(x, y, c) - (b ? b->mean(x, y, c) : 0.0);
      cells.add(sum / n);
    }
  return cells;
}

void expectSameExpectationByCells(const Film& a, const Film& b, const std::string& what) {
  int hw = a.width() / 2, hh = a.height() / 2;
  for (int region = 0; region < 4; ++region) {
    int x0 = (region % 2) * hw, y0 = (region / 2) * hh;
    for (std::size_t c = 0; c < a.channelCount(); ++c) {
      MeanEstimate d = cellMeans(a, &b, c, x0, y0, x0 + hw, y0 + hh);
      EXPECT_LT(std::abs(zScore(d, 0.0)), kComparisonZ)
          << what << ", region " << region << ", channel " << a.channels()[c] << ": " << describe(d, 0.0);
    }
  }
}

// A receiver plane (primaries at z = 0, facing +z, viewed from above) under
// a ceiling of secondaries (z = 1, facing down), in an empty scene: every
// technique sees every sample, except where a test makes it not.
ReuseVertices vertexAt(float px, float py, float qx, float qy) {
  ReuseVertices v;
  v.primary = v.secondary = true;
  v.x = Vec3(px, py, 0.0f);
  v.xShadingNormal = v.xGeometricNormal = Vec3(0, 0, 1);
  v.xWo = glm::normalize(Vec3(0.1f, 0.0f, 1.0f));
  v.xMaterial = 0;
  v.y = Vec3(qx, qy, 1.0f);
  v.yShadingNormal = v.yGeometricNormal = Vec3(0, 0, -1);
  v.suffix = LaneSpectrum(1.0);
  return v;
}

TEST(ReuseWeights, SumToOneOverTheTechniquesOfEachSample) {
  SceneDescription d = emptyScene(4, Vec3(0, 0, 5), Vec3(0, 0, 0), 30.0f);
  d.materials.push_back(diffuse("grey", SpectrumTable::constant(0.5, 300, 900, "grey")));
  Scene scene(d, catalog());
  std::vector<ReuseVertices> px;
  for (int i = 0; i < 9; ++i)
    px.push_back(vertexAt(0.1f * float(i % 3), 0.1f * float(i / 3), 0.7f * std::sin(float(i)), 0.5f * float(i % 4)));
  // Pixel 4 looks down through the plane: its x samples the lower
  // hemisphere, where its own y lies, facing up; no other technique samples
  // there, and x_4 samples none of the others.
  px[4].y = Vec3(0.0f, 0.0f, -1.0f);
  px[4].yShadingNormal = px[4].yGeometricNormal = Vec3(0, 0, 1);
  px[4].xShadingNormal = px[4].xGeometricNormal = Vec3(0, 0, -1);
  px[4].xWo = Vec3(0, 0, -1);
  // Pixel 7 offers no secondary.
  px[7].secondary = false;

  WavelengthSample lambda{};
  for (int j = 0; j < kLanes; ++j) lambda.lambda[j] = 450.0 + 50.0 * j, lambda.pdf[j] = 1.0 / 470.0;
  std::vector<LaneSpectrum> radiance(px.size(), LaneSpectrum(0.0));
  auto scratch = std::make_unique<ReuseBlockScratch>();
  PathStats stats;
  ReuseBlock(scene).gather(px, lambda, radiance, *scratch, stats);
  // Seven ceiling samples × the seven other techniques that can reach them.
  EXPECT_EQ(stats.rays, 7u * 7u) << "one shadow ray per (technique, other sample) pair that can connect";

  std::vector<double> w(px.size());
  for (int k = 0; k < 9; ++k) {
    ReuseBlock::weights(px, k, *scratch, w);
    double sum = 0.0;
    for (double x : w) {
      EXPECT_GE(x, 0.0);
      EXPECT_LE(x, 1.0);
      sum += x;
    }
    if (k == 7) {
      EXPECT_EQ(sum, 0.0) << "no secondary, no weights";
      continue;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << "sample " << k;
    if (k == 4) EXPECT_EQ(w[4], 1.0) << "only its own technique sees y_4's side";
    else EXPECT_EQ(w[4], 0.0) << "x_4 samples the other hemisphere";
  }
}

// The furnace (radiance L_e / (1 − a) everywhere) for the reused estimator,
// with occluders inside: boxes and spheres that emit and reflect like the
// sphere, which leaves the closed form unchanged (L = L_e / (1 − a) solves
// the rendering equation on any closed scene of one emission and one
// albedo) while neighbours' vertices hide from each other, so the
// visibility in the balance heuristic's denominator matters.
class ReuseFurnace : public ::testing::TestWithParam<int> {};

TEST_P(ReuseFurnace, ReadsTheClosedForm) {
  const double albedo = 0.6, scale = 0.01;
  SpectrumTable fl11 = catalog().loadSpectrum("FL11");
  SceneDescription d = furnaceScene(fl11, albedo, scale);
  d.camera.width = d.camera.height = 48;
  for (int i = 0; i < 6; ++i) {
    ShapeDesc s = d.shapes[0];
    s.flipNormals = false;
    Vec3 at(0.45f * std::cos(1.1f * float(i)), 0.4f * std::sin(1.7f * float(i)), 0.5f + 0.05f * float(i));
    if (i % 2) s.geometry = SphereShape{0.08f + 0.02f * float(i)};
    else s.geometry = BoxShape{Vec3(0.05f, 0.4f, 0.2f)};
    s.toWorld = glm::translate(Mat4(1.0f), at) * glm::rotate(Mat4(1.0f), 0.7f * float(i), Vec3(0, 1, 1));
    d.shapes.push_back(s);
  }
  Scene scene(d, catalog());
  WavelengthDistribution cmis{makeCmisDistribution(scene.sensor(), scene.lights(), 0.05)};
  RenderOutcome out = renderReuse(scene, cmis, GetParam(), 64, 11, 200);
  EXPECT_EQ(out.nonFinite, 0u);
  for (std::size_t c = 0; c < 3; ++c) {
    double expected = kKm * scale * integrateProduct(fl11, d.sensor.channels()[c].response) / (1.0 - albedo);
    MeanEstimate e = cellMeans(out.film, nullptr, c, 0, 0, 48, 48);
    EXPECT_LT(std::abs(zScore(e, expected)), kZTestSigmas) << d.sensor.channels()[c].name << ": " << describe(e, expected);
  }
}

INSTANTIATE_TEST_SUITE_P(Blocks, ReuseFurnace, ::testing::Values(1, 2, 4),
                         [](const ::testing::TestParamInfo<int>& b) { return "Block" + std::to_string(b.param); });

SceneDescription shippedScene(const char* name, int size) {
  SceneDescription d = parseSceneFile(dataDirectory() / "scenes" / name, catalog());
  d.camera.width = d.camera.height = size;
  d.camera.crop = {0, 0, 0, 0};
  return d;
}

struct ReuseCase {
  const char* file;
  const char* sampler;
  int block, spp;
};

class ReuseAgreesWithThePathTracer : public ::testing::TestWithParam<ReuseCase> {};

TEST_P(ReuseAgreesWithThePathTracer, OnEveryRegionAndChannel) {
  const ReuseCase& rc = GetParam();
  Scene scene(shippedScene(rc.file, 64), catalog());
  WavelengthDistribution w = makeWavelengthSampler(*fromName<WavelengthSampling>(rc.sampler), scene.sensor(), scene.lights());
  RenderOutcome reuse = renderReuse(scene, w, rc.block, rc.spp, 71, 8);
  EXPECT_EQ(reuse.nonFinite, 0u);
  Film path = renderPath(scene, w, rc.spp, 72, 8);
  expectSameExpectationByCells(reuse.film, path, std::string(rc.file) + " reuse vs path");
}

INSTANTIATE_TEST_SUITE_P(Scenes, ReuseAgreesWithThePathTracer,
                         ::testing::Values(ReuseCase{"cornell-fl11.json", "cmis", 2, 32},
                                           ReuseCase{"cornell-fl11.json", "hero", 4, 32},
                                           ReuseCase{"cornell-d65.json", "cmis", 3, 32},
                                           ReuseCase{"cornell-glossy.json", "cmis", 2, 64}),
                         [](const ::testing::TestParamInfo<ReuseCase>& p) {
                           std::string n = p.param.file;
                           n = n.substr(0, n.find('.'));
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n + "_" + p.param.sampler + "_block" + std::to_string(p.param.block);
                         });

// With blocks of one pixel, reuse is the path tracer: the same random
// numbers, the same tuple, the same roulette; only the arithmetic of the
// split at y rounds differently (99 % of pixels within 1e-6 relative; a
// rounding can flip a roulette decision now and then).
TEST(ReuseBlockOfOne, IsThePathTracer) {
  Scene scene(shippedScene("cornell-fl11.json", 32), catalog());
  WavelengthDistribution w = makeWavelengthSampler(WavelengthSampling::kCmis, scene.sensor(), scene.lights());
  Film reuse = renderReuse(scene, w, 1, 8, 3, 8).film;
  Film path = renderPath(scene, w, 8, 3, 8, true);
  int close = 0, total = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x, ++total) {
      double a = reuse.mean(x, y, 1), b = path.mean(x, y, 1);
      close += std::abs(a - b) <= 1e-6 * std::max(std::abs(b), 1e-3);
    }
  EXPECT_GT(close, total * 99 / 100) << close << " of " << total << " pixels agree to 1e-6";
}

TEST(ReuseDeterminism, SameSeedSameFilmForAnyThreadCount) {
  Scene scene(shippedScene("cornell-fl11.json", 40), catalog());
  WavelengthDistribution w = makeWavelengthSampler(WavelengthSampling::kCmis, scene.sensor(), scene.lights());
  auto run = [&](int threads, std::uint32_t seed) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return renderReuse(scene, w, 3, 4, seed, 6).film;
  };
  Film one = run(1, 5), two = run(2, 5);
  EXPECT_EQ(one.sums(), two.sums());
  EXPECT_NE(one.sums(), run(2, 6).sums());
}

}  // namespace
}  // namespace phosphor::test
