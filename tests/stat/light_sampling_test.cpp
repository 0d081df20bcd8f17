// Light sampling: points are uniform in area over an emitting mesh, lights
// are selected in proportion to their power at the hero wavelength times
// their reach at the shading point (by power alone past
// LightSet::kLightsSelectedByReach lights), and the pdf reported for a
// BSDF-sampled hit equals the sampling density (chi-square at
// test::kChiSquareAlpha, fixed seeds). A luminaire's reach bounds its
// candela.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/render/lights.h"
#include "core/render/shape_builder.h"
#include "support/chi_square.h"

namespace phosphor {
namespace {

WavelengthSample lanes(double l0, double l1, double l2, double l3) {
  WavelengthSample s;
  s.lambda = {l0, l1, l2, l3};
  s.pdf = {1, 1, 1, 1};
  return s;
}

// Two rectangles side by side, areas 1 and 3, as one emitting mesh: their
// triangles have three different sizes.
TriangleMesh twoRectangles() {
  ShapeDesc a, b;
  a.geometry = RectangleShape{1, 1};
  b.geometry = RectangleShape{3, 1};
  a.toWorld = glm::translate(Mat4(1.0f), Vec3(-0.5f, 0, 0));
  b.toWorld = glm::translate(Mat4(1.0f), Vec3(1.5f, 0, 0));
  TriangleMesh m = buildShape(a).mesh, mb = buildShape(b).mesh;
  auto base = static_cast<std::uint32_t>(m.positions.size());
  m.positions.insert(m.positions.end(), mb.positions.begin(), mb.positions.end());
  for (std::uint32_t i : mb.indices) m.indices.push_back(base + i);
  return m;
}

TEST(LightSampling, AreaLightPointsAreUniformInArea) {
  std::vector<TriangleMesh> meshes = {twoRectangles()};
  AreaLight a;
  a.mesh = 0;
  a.radiance = SpectrumTable::constant(1.0, 360, 830, "flat");
  LightSet lights({a}, meshes);
  LanePowers powers = lights.makeScratch();
  WavelengthSample lambda = lanes(500, 550, 600, 650);
  lights.evaluate(lambda, powers);

  // Bin the hit points on the 4 × 1 light into 40 × 10 cells of equal area.
  const int nx = 40, ny = 10, n = 400000;
  std::vector<double> observed(nx * ny, 0.0), expected(nx * ny, double(n) / (nx * ny));
  const Vec3 p(0.3f, 0.2f, 2.0f);  // above the light, which faces +z
  test::TestRng rng(11);
  for (int i = 0; i < n; ++i) {
    auto s = lights.sample(p, rng.uniform(), Vec2(float(rng.uniform()), float(rng.uniform())), powers);
    ASSERT_TRUE(s);
    Vec3 q = p + s->wi * s->distance;
    int cx = std::clamp(int((q.x + 1.0f) / 4.0f * nx), 0, nx - 1);
    int cy = std::clamp(int((q.y + 0.5f) * ny), 0, ny - 1);
    observed[cy * nx + cx] += 1;
    // The solid-angle pdf is d² / (A cos θ_l).
    float cosL = std::abs(s->wi.z);
    ASSERT_NEAR(s->pdfSolidAngle, s->distance * s->distance / (4.0f * cosL), 1e-3f * s->pdfSolidAngle);
  }
  auto r = test::chiSquareTest(observed, expected);
  EXPECT_GT(r.pValue, test::kChiSquareAlpha) << r.describe();
}

// Three point lights whose spectra differ, so that the selection depends on
// λ, at distances 1, √2 and √2 from the origin.
LightSet threePointLights(std::vector<TriangleMesh>& meshes, std::size_t padding = 0) {
  std::vector<Light> ls;
  ls.push_back(PointLight{{0, 0, 1}, SpectrumTable({400, 700}, {1, 0}, "falling")});
  ls.push_back(PointLight{{0, 1, 1}, SpectrumTable({400, 700}, {0, 1}, "rising")});
  ls.push_back(PointLight{{1, 0, 1}, SpectrumTable::constant(0.25, 400, 700, "flat")});
  // Dark lights far away, to go past kLightsSelectedByReach.
  for (std::size_t i = 0; i < padding; ++i)
    ls.push_back(PointLight{{0, 0, -100.0f - float(i)}, SpectrumTable::constant(0.0, 400, 700, "dark")});
  return LightSet(ls, meshes);
}

// Chi-square of the chosen light against `weight` (Φ_l(λ_0) times the
// light's reach at the origin), and each lane's selection probability
// against the same weights at that lane.
void expectSelection(const LightSet& lights, const std::vector<double>& reach, std::uint64_t seed) {
  LanePowers powers = lights.makeScratch();
  lights.evaluate(lanes(450, 500, 600, 650), powers);
  auto weight = [&](std::size_t l, int k) { return powers.perLight[l][k] * reach[l]; };
  double total = weight(0, 0) + weight(1, 0) + weight(2, 0);
  const int n = 300000;
  std::vector<double> observed(3, 0.0), expected(3);
  for (std::size_t i = 0; i < 3; ++i) expected[i] = n * weight(i, 0) / total;
  test::TestRng rng(seed);
  for (int i = 0; i < n; ++i) {
    auto s = lights.sample(Vec3(0), rng.uniform(), Vec2(0.5f), powers);
    ASSERT_TRUE(s);
    std::size_t which = s->wi.y > 0.5f ? 1 : (s->wi.x > 0.5f ? 2 : 0);
    ASSERT_EQ(s->light, which);
    observed[which] += 1;
    for (int k = 0; k < kLanes; ++k) {
      double lane = weight(0, k) + weight(1, k) + weight(2, k);
      ASSERT_NEAR(s->selection[k], weight(which, k) / lane, 1e-12);
    }
  }
  auto r = test::chiSquareTest(observed, expected);
  EXPECT_GT(r.pValue, test::kChiSquareAlpha) << r.describe();
}

// A few lights: power at the hero times the point light's 1 / d², so the
// nearer light (d = 1) counts twice as much as the others (d² = 2).
TEST(LightSampling, SelectionFollowsPowerTimesReachAtTheHero) {
  std::vector<TriangleMesh> meshes;
  LightSet lights = threePointLights(meshes);
  ASSERT_TRUE(lights.reachSelects());
  expectSelection(lights, {1.0, 0.5, 0.5}, 12);
}

// More than kLightsSelectedByReach: power alone.
TEST(LightSampling, ManyLightsAreSelectedByPowerAlone) {
  std::vector<TriangleMesh> meshes;
  LightSet lights = threePointLights(meshes, LightSet::kLightsSelectedByReach);
  ASSERT_FALSE(lights.reachSelects());
  expectSelection(lights, {1.0, 1.0, 1.0}, 15);
}

// The two rectangles as one area light with a rising spectrum, and a point
// light above them, with powers at four lanes. Not copyable: the light set
// points at the meshes.
struct AreaAndPointLights {
  std::vector<TriangleMesh> meshes{twoRectangles()};
  LightSet lights;
  LanePowers powers;
  AreaAndPointLights() {
    AreaLight a;
    a.mesh = 0;
    a.radiance = SpectrumTable({400, 700}, {1, 2}, "ramp");
    PointLight other{{0, 0, 5}, SpectrumTable::constant(3.0, 400, 700, "flat")};
    lights = LightSet({a, other}, meshes);
    powers = lights.makeScratch();
    lights.evaluate(lanes(410, 480, 560, 690), powers);
  }
  AreaAndPointLights(const AreaAndPointLights&) = delete;
};

TEST(LightSampling, HitPdfMatchesTheSamplingPdf) {
  AreaAndPointLights scene;
  const LightSet& lights = scene.lights;
  const LanePowers& powers = scene.powers;
  test::TestRng rng(13);
  const Vec3 p(0.1f, -0.1f, 1.5f);
  for (int i = 0; i < 1000; ++i) {
    auto s = lights.sample(p, rng.uniform(), Vec2(float(rng.uniform()), float(rng.uniform())), powers);
    if (!s || s->delta) continue;
    LaneSpectrum hit = lights.pdfOfHit(0, p, s->distance, -s->wi.z, powers);  // the light faces +z
    for (int k = 0; k < kLanes; ++k)
      EXPECT_NEAR(hit[k], s->selection[k] * s->pdfSolidAngle, 1e-4 * hit[k]);
  }
}

// In front of the area light, the choice between it and the point light
// follows Φ_l(λ_0) r_l(p) with r_l the reach LightSet::reachAt reports
// (its cosine and distance terms included), and the hit pdf of the area
// light's samples agrees with the selection they were drawn with.
TEST(LightSampling, AreaAndPointLightAreChosenByPowerTimesReach) {
  AreaAndPointLights scene;
  const LightSet& lights = scene.lights;
  ASSERT_TRUE(lights.reachSelects());
  test::TestRng rng(18);
  for (const Vec3& p : {Vec3(0.1f, -0.1f, 1.5f), Vec3(2.5f, 0.4f, 0.3f), Vec3(-1.0f, 0.2f, 4.0f)}) {
    double reach[2];
    lights.reachAt(p, reach);
    double w0 = scene.powers.perLight[0][0] * reach[0], w1 = scene.powers.perLight[1][0] * reach[1];
    ASSERT_GT(w0, 0.0);
    ASSERT_GT(w1, 0.0);
    const int n = 100000;
    std::vector<double> observed(2, 0.0), expected = {n * w0 / (w0 + w1), n * w1 / (w0 + w1)};
    int areaSamples = 0;
    for (int i = 0; i < n; ++i) {
      auto s = lights.sample(p, rng.uniform(), Vec2(float(rng.uniform()), float(rng.uniform())), scene.powers);
      ASSERT_TRUE(s);
      observed[s->light] += 1;
      if (s->delta) continue;
      ++areaSamples;
      LaneSpectrum hit = lights.pdfOfHit(0, p, s->distance, -s->wi.z, scene.powers);
      for (int k = 0; k < kLanes; ++k) ASSERT_NEAR(hit[k], s->selection[k] * s->pdfSolidAngle, 1e-4 * hit[k]);
    }
    EXPECT_GT(areaSamples, n / 20);
    auto r = test::chiSquareTest(observed, expected);
    EXPECT_GT(r.pValue, test::kChiSquareAlpha) << r.describe();
  }
}

// Behind the one-sided area light (it faces +z) its reach is zero: every
// sample there is the point light's, with probability 1 at every lane.
TEST(LightSampling, BehindAOneSidedLampOnlyTheOtherLightIsChosen) {
  AreaAndPointLights scene;
  const LightSet& lights = scene.lights;
  test::TestRng rng(16);
  for (const Vec3& p : {Vec3(0.1f, -0.1f, -0.5f), Vec3(3.0f, 2.0f, -1e-3f), Vec3(-1.0f, 0.3f, -40.0f)}) {
    double reach[2];
    lights.reachAt(p, reach);
    EXPECT_EQ(reach[0], 0.0);
    EXPECT_GT(reach[1], 0.0);
    for (int i = 0; i < 200; ++i) {
      auto s = lights.sample(p, rng.uniform(), Vec2(float(rng.uniform()), float(rng.uniform())), scene.powers);
      ASSERT_TRUE(s);
      EXPECT_TRUE(s->delta);
      for (int k = 0; k < kLanes; ++k) EXPECT_EQ(s->selection[k], 1.0);
    }
  }
}

// A luminaire's reach bounds its candela by bands of height in its frame:
// for types C, A and B, with lobes and holes, the table's interpolated
// candela toward any direction is at most its band's bound, and a band the
// table is dark over (a downlight's upper half) is exactly zero.
TEST(LightSampling, LuminaireBandsBoundTheCandela) {
  auto table = [](PhotometricType type, double vLow, double vHigh, auto f) {
    std::vector<double> h, v, cd;
    for (double x = 0; x <= 90 + 1e-9; x += 15) h.push_back(x);
    for (double x = vLow; x <= vHigh + 1e-9; x += 7.5) v.push_back(x);
    for (double a : h)
      for (double b : v) cd.push_back(f(a, b));
    return expandSymmetry(type, PhotometricSymmetry::Quadrant, h, v, cd);
  };
  auto lobes = [](double a, double b) { return 100.0 + 90.0 * std::sin(0.21 * a + 0.13 * b); };
  const PhotometricTable tables[] = {
      table(PhotometricType::C, 0, 90, lobes),    // a downlight: nothing above
      table(PhotometricType::C, 0, 180, lobes),
      table(PhotometricType::A, -90, 90, lobes),
      table(PhotometricType::B, -90, 90, lobes),
      table(PhotometricType::C, 30, 120, [](double, double b) { return b < 60 ? 0.0 : 500.0; }),
  };
  test::TestRng rng(17);
  for (const PhotometricTable& t : tables) {
    const auto bands = LightSet::candelaBoundByHeight(t);
    for (int i = 0; i < 200000; ++i) {
      double z = 2.0 * rng.uniform() - 1.0, phi = 2.0 * 3.14159265358979 * rng.uniform(), s = std::sqrt(1 - z * z);
      Vec3 d(float(s * std::cos(phi)), float(s * std::sin(phi)), float(z));
      d = glm::normalize(d);
      double candela = t.intensity({d.x, d.y, d.z});
      int band = LightSet::heightBand(d.z);
      ASSERT_LE(candela, bands[band] * (1.0 + 1e-6)) << "z " << d.z;
    }
  }
  // Dark bands are zero, beyond the 1e-3 widening: the downlight's from
  // z = 1/16 up; the hole's below γ = 52.5° (z = −0.609), the last zero
  // row before the 500 cd at 60°.
  const auto downlight = LightSet::candelaBoundByHeight(tables[0]);
  for (int b = 17; b < LightSet::kLuminaireBands; ++b) EXPECT_EQ(downlight[b], 0.0f) << "band " << b;
  EXPECT_GT(downlight[15], 0.0f);
  const auto hole = LightSet::candelaBoundByHeight(tables[4]);
  for (int b = 0; b <= 5; ++b) EXPECT_EQ(hole[b], 0.0f) << "band " << b;
  EXPECT_EQ(hole[6], 500.0f);
}

// The path tracer's in-place form reuses one LightSample for every vertex:
// each call must overwrite all of it, whichever kind of light the last call
// chose (an area sample after a point light must not stay "delta").
TEST(LightSampling, InPlaceSampleOverwritesEveryField) {
  AreaAndPointLights scene;
  const LightSet& lights = scene.lights;
  const LanePowers& powers = scene.powers;
  test::TestRng rng(14);
  const Vec3 p(0.1f, -0.1f, 1.5f);
  LightSample reused;
  int kinds[2] = {0, 0};
  for (int i = 0; i < 2000; ++i) {
    double uLight = rng.uniform();
    Vec2 uPoint(float(rng.uniform()), float(rng.uniform()));
    std::optional<LightSample> fresh = lights.sample(p, uLight, uPoint, powers);
    ASSERT_EQ(lights.sample(p, uLight, uPoint, powers, reused), fresh.has_value());
    if (!fresh) continue;
    ++kinds[fresh->delta];
    EXPECT_EQ(reused.delta, fresh->delta);
    EXPECT_EQ(reused.light, fresh->light);
    EXPECT_EQ(reused.wi, fresh->wi);
    EXPECT_EQ(reused.distance, fresh->distance);
    EXPECT_EQ(reused.pdfSolidAngle, fresh->pdfSolidAngle);
    EXPECT_EQ(reused.target.position, fresh->target.position);
    EXPECT_EQ(reused.target.geometricNormal, fresh->target.geometricNormal);
    EXPECT_EQ(reused.target.error, fresh->target.error);
    EXPECT_EQ(reused.target.primitive.mesh, fresh->target.primitive.mesh);
    EXPECT_EQ(reused.target.primitive.triangle, fresh->target.primitive.triangle);
    for (int k = 0; k < kLanes; ++k) {
      EXPECT_EQ(reused.emitted[k], fresh->emitted[k]);
      EXPECT_EQ(reused.selection[k], fresh->selection[k]);
    }
  }
  EXPECT_GT(kinds[0], 100);  // both kinds were drawn, and followed each other
  EXPECT_GT(kinds[1], 100);
}

TEST(LightSampling, PowerFactorsAreClosedForms) {
  constexpr double pi = 3.14159265358979323846;
  AreaLight a;
  a.area = 2.0f;
  EXPECT_NEAR(powerFactor(a), 2 * pi, 1e-12);
  a.twoSided = true;
  EXPECT_NEAR(powerFactor(a), 4 * pi, 1e-12);
  EXPECT_NEAR(powerFactor(PointLight{}), 4 * pi, 1e-12);
  // A spot with a hard edge at 60° (cos = 0.5) covers 2π (1 − 0.5) sr.
  SpotLight s;
  s.cosCone = s.cosFalloffStart = 0.5f;
  EXPECT_NEAR(powerFactor(s), pi, 1e-6);
}

}  // namespace
}  // namespace phosphor
