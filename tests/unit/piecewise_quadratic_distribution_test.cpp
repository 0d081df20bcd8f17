// Deterministic properties of the tabulated distribution: normalisation, the
// pdf equals the normalised function, the CDF inverts exactly, and samples
// never land where the density is zero. Its sampling law is chi-square
// tested in tests/stat/.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>
#include <initializer_list>
#include <type_traits>
#include <stdexcept>
#include <vector>

#include "spectral/piecewise_quadratic_distribution.h"
#include "spectral/segment_cdf_inverse.h"
#include "support/chi_square.h"

namespace phosphor {
namespace {

// The bits of a double: "the same bits" tells 0 from -0, as == does not.
std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

SpectrumTable bumpy() {
  return SpectrumTable({380, 400, 401, 450, 451, 600, 700}, {0, 2, 0, 0, 5, 1, 0}, "bumpy");
}

TEST(PiecewiseQuadraticDistribution, PdfIsTheNormalisedTable) {
  SpectrumTable t = bumpy();
  auto d = PiecewiseQuadraticDistribution::fromTable(t);
  // ∫ t by trapezoids: 20*2/2 + 1*2/2 + 0 + 1*5/2 + 149*6/2 + 100*1/2
  double integral = 20.0 + 1.0 + 2.5 + 447.0 + 50.0;
  EXPECT_NEAR(d.integral(), integral, 1e-12 * integral);
  for (double l = 370; l < 710; l += 0.37) EXPECT_NEAR(d.pdf(l), t.eval(l) / integral, 1e-14) << l;
}

TEST(PiecewiseQuadraticDistribution, ProductPdfIsTheNormalisedProduct) {
  SpectrumTable a = bumpy();
  SpectrumTable b({390, 500, 650}, {1, 0.2, 3}, "b");
  auto d = PiecewiseQuadraticDistribution::fromProduct(a, b);
  EXPECT_EQ(d.minValue(), 390);
  EXPECT_EQ(d.maxValue(), 650);
  for (double l = 391; l < 649; l += 0.29)
    EXPECT_NEAR(d.pdf(l) * d.integral(), a.eval(l) * b.eval(l), 1e-12) << l;
}

TEST(PiecewiseQuadraticDistribution, SamplingInvertsTheCdf) {
  SpectrumTable a = bumpy();
  SpectrumTable b({390, 500, 650}, {1, 0.2, 3}, "b");
  auto d = PiecewiseQuadraticDistribution::fromProduct(a, b);
  test::TestRng rng(7);
  for (int i = 0; i < 20000; ++i) {
    double u = rng.uniform();
    double l = d.sample(u);
    EXPECT_NEAR(d.cdf(l), u, 1e-12);
    EXPECT_GT(d.pdf(l), 0.0) << "u = " << u;  // never where the density is zero
  }
  EXPECT_EQ(d.sample(0.0), d.sample(0.0));
  EXPECT_LE(d.sample(1.0), d.maxValue());
  EXPECT_EQ(d.cdf(300), 0.0);
  EXPECT_EQ(d.cdf(800), 1.0);
}

TEST(PiecewiseQuadraticDistribution, SkipsIntervalsWithoutMass) {
  // Mass only on [450, 451]: every sample lands there, including u = 0 and 1.
  SpectrumTable t({400, 450, 451, 500}, {0, 0, 1, 0}, "step");
  SpectrumTable window({449, 452}, {1, 1}, "window");
  auto d = PiecewiseQuadraticDistribution::fromProduct(t, window);
  for (double u : {0.0, 1e-12, 0.5, 1.0 - 1e-12, 1.0}) {
    double l = d.sample(u);
    EXPECT_GE(l, 450.0);
    EXPECT_LE(l, 452.0);
  }
}

TEST(PiecewiseQuadraticDistribution, NeverReturnsAPointOfZeroDensity) {
  // Found by the CSV fuzzer on data/spectra/sodium-lps.csv: u = 0 (and any u
  // on a segment boundary) inverted to the exact foot of a line, where the
  // density is 0, and the caller divides by it. The sampler's u is k/2^32,
  // and each lane's u is shifted by a quarter, so this happened once in
  // about 2^30 paths.
  // And one from the same fuzzer: a foot so small against the peak that its
  // normalised density underflows to 0.
  SpectrumTable t = bumpy();
  // Or where x itself rounds onto the foot.
  SpectrumTable extreme({588.0, 588.05, 588.1, 589.6, 590.6}, {0, 6.7e-20, 0, 1.2, 8e296}, "extreme");
  SpectrumTable tinyRamp({218.995, 588.045}, {0, 9e-158}, "tiny ramp");
  for (const auto& d : {PiecewiseQuadraticDistribution::fromTable(t),
                        PiecewiseQuadraticDistribution::fromProduct(t, t),
                        PiecewiseQuadraticDistribution::fromTable(extreme),
                        PiecewiseQuadraticDistribution::fromTable(tinyRamp)}) {
    std::vector<double> us{0.0, 0.25, 0.5, 0.75, 1.0 - 0x1p-32};
    for (double x : t.wavelengths()) us.push_back(d.cdf(x));
    for (double x : extreme.wavelengths()) us.push_back(d.cdf(x));
    for (double u : us) {
      if (u >= 1.0) continue;
      double l = d.sample(u);
      EXPECT_GT(d.pdf(l), 0.0) << "u = " << u << ", lambda = " << l;
      auto s = d.sampleWithPdf(u);
      EXPECT_EQ(s.x, l);
      EXPECT_GT(s.pdf, 0.0) << "u = " << u;
      EXPECT_NEAR(d.cdf(l), u, 1e-12);
    }
  }
}

// The segment search (a guide table, then a forward scan or, across many
// breakpoints without mass, bisection) lands in the segment whose CDF
// brackets u: the same as a search over every breakpoint. Two lines on a
// 1 nm grid leave runs of about 150 zero-mass breakpoints at one CDF value.
TEST(PiecewiseQuadraticDistribution, FindsTheSegmentWhoseCdfBracketsU) {
  std::vector<double> lambda, value;
  for (int l = 400; l <= 700; ++l) {
    lambda.push_back(l);
    value.push_back(l == 450 ? 3.0 : l >= 600 && l <= 602 ? 1.0 : l > 640 && l < 660 ? 0.01 * (l - 640) : 0.0);
  }
  const SpectrumTable t(lambda, value, "lines");
  const auto d = PiecewiseQuadraticDistribution::fromTable(t);
  std::vector<double> cdf;
  for (double l : lambda) cdf.push_back(d.cdf(l));
  test::TestRng rng(3);
  std::vector<double> us;
  for (int i = 0; i < 20000; ++i) us.push_back(rng.uniform());
  // Just above each plateau's CDF value: the search must cross the run.
  for (double c : cdf)
    if (c > 0.0 && c < 1.0) us.push_back(std::nextafter(c + 1e-12, 1.0));
  for (double u : us) {
    const auto s = d.sampleWithPdf(u);
    const std::size_t i = std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin() - 1;
    ASSERT_LT(i + 1, lambda.size()) << "u = " << u;
    EXPECT_GE(s.x, lambda[i]) << "u = " << u;
    EXPECT_LE(s.x, lambda[i + 1]) << "u = " << u;
    EXPECT_GT(s.pdf, 0.0) << "u = " << u;
    EXPECT_NEAR(d.cdf(s.x), u, 1e-12);
  }
}

// Four lanes at once (AVX2 where present, else the baseline's per-lane
// search and paired solves) against each lane alone, bit for bit; every
// window of four in `us`, so that each u sits in every lane. Returns the
// number of lanes compared.
int expectFourLanesEqualEachAlone(const PiecewiseQuadraticDistribution& d, const std::vector<double>& us) {
  int checked = 0;
  for (std::size_t i = 0; i + 4 <= us.size(); ++i) {
    const std::array<double, 4> u{us[i], us[i + 1], us[i + 2], us[i + 3]};
    for (bool baseline : {false, true}) {
      std::array<PiecewiseQuadraticDistribution::Sample, 4> lanes;
      d.sampleWithPdf(u, lanes, baseline);
      for (int j = 0; j < 4; ++j) {
        const auto alone = d.sampleWithPdf(u[j]);
        const bool same = bits(lanes[j].x) == bits(alone.x) && bits(lanes[j].pdf) == bits(alone.pdf);
        EXPECT_TRUE(same) << "u = " << u[j] << " in lane " << j << ", baseline " << baseline << ": " << lanes[j].x
                          << ", pdf " << lanes[j].pdf << " against " << alone.x << ", pdf " << alone.pdf;
        if (!same) return checked;
        ++checked;
      }
    }
  }
  return checked;
}

// Two lines and a ramp on a 1 nm grid: runs of about 150 zero-mass
// breakpoints at one CDF value, which the segment search bisects.
SpectrumTable lines() {
  std::vector<double> lambda, value;
  for (int l = 400; l <= 700; ++l) {
    lambda.push_back(l);
    value.push_back(l == 450 ? 3.0 : l >= 600 && l <= 602 ? 1.0 : l > 640 && l < 660 ? 0.01 * (l - 640) : 0.0);
  }
  return SpectrumTable(lambda, value, "lines");
}

// A path's lanes are inverted in lockstep (WavelengthDistribution::
// sampleTuple): a lane that converges first must stay where it stopped
// while the others go on, so that each equals its own single inversion bit
// for bit. The u values mix easy points with the feet of lines, where
// bisection takes many more steps than Newton does elsewhere, and u just
// past each breakpoint's CDF, where the search must cross a run of
// zero-mass breakpoints.
TEST(PiecewiseQuadraticDistribution, LanesInvertedTogetherEqualEachAlone) {
  SpectrumTable t = bumpy();
  SpectrumTable extreme({588.0, 588.05, 588.1, 589.6, 590.6}, {0, 6.7e-20, 0, 1.2, 8e296}, "extreme");
  SpectrumTable b({390, 500, 650}, {1, 0.2, 3}, "b");
  const SpectrumTable l = lines();
  test::TestRng rng(8);
  int checked = 0;
  for (const auto& d : {PiecewiseQuadraticDistribution::fromProduct(t, b),
                        PiecewiseQuadraticDistribution::fromTable(extreme),
                        PiecewiseQuadraticDistribution::fromProduct(t, t), PiecewiseQuadraticDistribution::fromTable(l),
                        PiecewiseQuadraticDistribution::fromProduct(l, b)}) {
    std::vector<double> us;
    for (const SpectrumTable* table : std::initializer_list<const SpectrumTable*>{&t, &extreme, &l})
      for (double x : table->wavelengths()) {
        const double c = d.cdf(x);
        us.push_back(std::nextafter(c, 0.0));  // inverts to the segment's end, or beside it
        us.push_back(c);
        us.push_back(std::nextafter(c, 1.0));
      }
    for (int i = 0; i < 400; ++i) us.push_back(rng.uniform());
    us.push_back(0.0);
    for (double& x : us) x = std::min(x, 1.0 - 0x1p-32);
    checked += expectFourLanesEqualEachAlone(d, us);
  }
  EXPECT_GT(checked, 20000);
}

// The vector code covers u in [0, 1) and points strictly inside their
// segment; other lanes are redone alone, and must still match, beside
// ordinary ones: u = 1, past it, negative, NaN, and the u of each
// breakpoint, which inverts onto a segment's end or a line's foot.
TEST(PiecewiseQuadraticDistribution, LanesTheVectorCodeLeavesAreInvertedAlone) {
  const SpectrumTable l = lines();
  SpectrumTable extreme({588.0, 588.05, 588.1, 589.6, 590.6}, {0, 6.7e-20, 0, 1.2, 8e296}, "extreme");
  int checked = 0;
  for (const auto& d :
       {PiecewiseQuadraticDistribution::fromTable(l), PiecewiseQuadraticDistribution::fromTable(extreme)}) {
    std::vector<double> us{0.3, 1.0, 0.7, std::nan(""), 0.1, -0.0, 0.9, -0.25, 0.5, 1.5, 0.2, 1.0 - 0x1p-53, 0.6};
    for (double x : l.wavelengths()) {
      us.push_back(d.cdf(x));
      us.push_back(0.37);
    }
    checked += expectFourLanesEqualEachAlone(d, us);
  }
  EXPECT_GT(checked, 2000);
}

// The lanes' cubics are solved in vectors of four where the processor has
// AVX2 and in pairs where it does not (the baseline x86-64 build); the test
// above runs both through the distribution. Here the solver itself is run
// at every width, compiled for this file's target, on the same cubics: steep and flat, a density that
// vanishes at one end (a line's foot), tiny and huge masses, and targets at
// 0, the mass and in between. Every width must give the double's answer.
TEST(PiecewiseQuadraticDistribution, SegmentSolverGivesTheSameBitsAtEveryWidth) {
  using segment_inverse::Lanes;
  using segment_inverse::SegmentCdf;
  test::TestRng rng(21);
  constexpr std::size_t kCount = 4000;
  std::vector<SegmentCdf<double>> cubic;
  for (std::size_t k = 0; k < kCount; ++k) {
    // The density through its values at t = 0, 1/2, 1, some of them zero.
    double scale = std::ldexp(1.0, static_cast<int>(rng.uniform() * 120.0) - 60);
    double d0 = k % 5 == 0 ? 0.0 : rng.uniform() * scale, d1 = k % 7 == 0 ? 0.0 : rng.uniform() * scale;
    double dm = 0.5 * (d0 + d1) * (0.6 + 0.8 * rng.uniform());
    SegmentCdf<double> c;
    c.c0 = d0, c.c1 = 4.0 * dm - 3.0 * d0 - d1, c.c2 = 2.0 * d0 + 2.0 * d1 - 4.0 * dm;
    c.halfC1 = 0.5 * c.c1, c.thirdC2 = c.c2 / 3.0;
    c.h = k % 3 == 0 ? 0.05 : 1.0 + 10.0 * rng.uniform();
    c.mass = c.h * (c.c0 + c.halfC1 + c.thirdC2);
    if (!(c.mass > 0.0)) continue;
    double u = k % 11 == 0 ? 0.0 : k % 13 == 0 ? 1.0 : rng.uniform();
    c.need = u * c.mass;
    cubic.push_back(c);
  }
  cubic.resize(cubic.size() / 4 * 4);
  std::vector<double> alone(cubic.size());
  for (std::size_t k = 0; k < cubic.size(); ++k) alone[k] = segment_inverse::solve(cubic[k]);
  auto widthOf = [&]<std::size_t W>(std::integral_constant<std::size_t, W>) {
    std::vector<double> t(cubic.size());
    for (std::size_t f = 0; f < cubic.size(); f += W) {
      double col[8][W];
      for (std::size_t j = 0; j < W; ++j) {
        const SegmentCdf<double>& c = cubic[f + j];
        double fields[8] = {c.c0, c.c1, c.c2, c.halfC1, c.thirdC2, c.h, c.need, c.mass};
        for (int m = 0; m < 8; ++m) col[m][j] = fields[m];
      }
      using V = Lanes<W>;
      using segment_inverse::load;
      SegmentCdf<V> v{load<V>(col[0]), load<V>(col[1]), load<V>(col[2]), load<V>(col[3]),
                      load<V>(col[4]), load<V>(col[5]), load<V>(col[6]), load<V>(col[7])};
      segment_inverse::store(segment_inverse::solve(v), t.data() + f);
    }
    return t;
  };
  const std::vector<double> pairs = widthOf(std::integral_constant<std::size_t, 2>{});
  const std::vector<double> fours = widthOf(std::integral_constant<std::size_t, 4>{});
  for (std::size_t k = 0; k < cubic.size(); ++k) {
    ASSERT_EQ(bits(pairs[k]), bits(alone[k])) << "cubic " << k << ", in pairs";
    ASSERT_EQ(bits(fours[k]), bits(alone[k])) << "cubic " << k << ", in fours";
    ASSERT_TRUE(alone[k] >= 0.0 && alone[k] <= 1.0) << "cubic " << k;
  }
  EXPECT_GT(cubic.size(), 3000u);
}

TEST(PiecewiseQuadraticDistribution, RejectsDegenerateInput) {
  SpectrumTable zero({400, 500}, {0, 0}, "zero");
  EXPECT_THROW(PiecewiseQuadraticDistribution::fromTable(zero), std::invalid_argument);
  EXPECT_THROW(PiecewiseQuadraticDistribution({400}, [](double) { return 1.0; }),
               std::invalid_argument);
  EXPECT_THROW(PiecewiseQuadraticDistribution({400, 400}, [](double) { return 1.0; }),
               std::invalid_argument);
}

}  // namespace
}  // namespace phosphor
