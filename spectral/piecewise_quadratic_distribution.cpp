#include "piecewise_quadratic_distribution.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "segment_cdf_inverse.h"
#include "spectrum_integral.h"

namespace phosphor {

PiecewiseQuadraticDistribution::PiecewiseQuadraticDistribution(
    std::vector<double> breakpoints, const std::function<double(double)>& f)
    : x_(std::move(breakpoints)) {
  if (x_.size() < 2) throw std::invalid_argument("distribution needs at least two breakpoints");
  segment_.reserve(x_.size() - 1);
  cdf_.reserve(x_.size());
  cdf_.push_back(0.0);
  for (std::size_t i = 0; i + 1 < x_.size(); ++i) {
    double h = x_[i + 1] - x_[i];
    if (!(h > 0.0)) throw std::invalid_argument("distribution breakpoints must increase");
    // Interpolate through t = 1/4, 1/2, 3/4 (interior), Lagrange form solved
    // for the monomial coefficients.
    double fa = std::max(0.0, f(x_[i] + 0.25 * h));
    double fb = std::max(0.0, f(x_[i] + 0.5 * h));
    double fc = std::max(0.0, f(x_[i] + 0.75 * h));
    Segment s;
    s.c2 = 8.0 * (fa - 2.0 * fb + fc);
    s.c1 = 2.0 * (fc - fa) - s.c2;
    s.c0 = fb - 0.5 * s.c1 - 0.25 * s.c2;
    // Rounding can leave a tiny negative end value on a segment that touches
    // zero (a line's foot); clamp the ends so the density stays non-negative.
    if (s.c0 < 0.0) { s.c1 += s.c0; s.c0 = 0.0; }
    double end = s.c0 + s.c1 + s.c2;
    if (end < 0.0) s.c1 -= end;
    s.halfC1 = 0.5 * s.c1;
    s.thirdC2 = s.c2 / 3.0;
    s.h = h;
    segment_.push_back(s);
    cdf_.push_back(cdf_.back() + segmentCdf(i, 1.0));
  }
  integral_ = cdf_.back();
  if (!(integral_ > 0.0) || !std::isfinite(integral_))
    throw std::invalid_argument("distribution has no positive finite mass");
  buildGuide();
}

void PiecewiseQuadraticDistribution::buildGuide() {
  // A power of two cells, so that k / size and u · size are exact; four
  // per segment, so that most cells hold one or two breakpoints.
  std::size_t cells = 1;
  while (cells < 4 * segment_.size() && cells < 16384) cells *= 2;
  guide_.resize(cells + 1);
  for (std::size_t k = 0; k <= cells; ++k) {
    double target = (double(k) / double(cells)) * integral_;
    guide_[k] = upperBoundIndex(target, 0, cdf_.size());
  }
}

// The first index in [lo, hi) whose cdf_ exceeds target, or hi.
std::size_t PiecewiseQuadraticDistribution::upperBoundIndex(double target, std::size_t lo, std::size_t hi) const {
  return static_cast<std::size_t>(std::upper_bound(cdf_.begin() + lo, cdf_.begin() + hi, target) - cdf_.begin());
}

PiecewiseQuadraticDistribution PiecewiseQuadraticDistribution::fromTable(const SpectrumTable& a) {
  std::vector<double> x(a.wavelengths().begin(), a.wavelengths().end());
  return PiecewiseQuadraticDistribution(std::move(x), [&](double l) { return a.eval(l); });
}

PiecewiseQuadraticDistribution PiecewiseQuadraticDistribution::fromProduct(const SpectrumTable& a,
                                                                           const SpectrumTable& b) {
  const SpectrumTable* tables[] = {&a, &b};
  double lo = std::max(a.minLambda(), b.minLambda()), hi = std::min(a.maxLambda(), b.maxLambda());
  return PiecewiseQuadraticDistribution(unionBreakpoints(tables, lo, hi),
                                        [&](double l) { return a.eval(l) * b.eval(l); });
}

double PiecewiseQuadraticDistribution::segmentCdf(std::size_t i, double t) const {
  const Segment& s = segment_[i];
  return segment_inverse::cdfAt(s.h, s.c0, s.halfC1, s.thirdC2, t);
}

std::size_t PiecewiseQuadraticDistribution::segmentIndex(double x) const {
  auto it = std::upper_bound(x_.begin(), x_.end(), x);
  std::size_t i = static_cast<std::size_t>(it - x_.begin());
  return std::clamp<std::size_t>(i, 1, segment_.size()) - 1;
}

double PiecewiseQuadraticDistribution::density(std::size_t i, double x) const {
  const Segment& s = segment_[i];
  double t = (x - x_[i]) / (x_[i + 1] - x_[i]);
  return std::max(0.0, s.c0 + t * (s.c1 + t * s.c2)) / integral_;
}

double PiecewiseQuadraticDistribution::pdf(double x) const {
  if (!(x >= x_.front() && x <= x_.back())) return 0.0;
  return density(segmentIndex(x), x);
}

double PiecewiseQuadraticDistribution::cdf(double x) const {
  if (!(x > x_.front())) return 0.0;
  if (x >= x_.back()) return 1.0;
  std::size_t i = segmentIndex(x);
  double t = (x - x_[i]) / (x_[i + 1] - x_[i]);
  return (cdf_[i] + segmentCdf(i, t)) / integral_;
}

double PiecewiseQuadraticDistribution::targetMass(double u) const {
  // u = 0 would select the first segment with any mass at all, however
  // little; one whose density, normalised, underflows to 0 (a table spanning
  // 1e-20 to 1e296, found by the CSV fuzzer) cannot be divided by. A floor
  // of 2^-60 of the mass moves only that single u.
  return std::max(std::clamp(u, 0.0, 1.0) * integral_, 0x1p-60 * integral_);
}

std::size_t PiecewiseQuadraticDistribution::sampledSegment(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  double target = targetMass(u);
  // The first breakpoint whose cumulative mass exceeds the target ends the
  // chosen segment, which therefore has positive mass. Guide cell k covers
  // u in [k/n, (k+1)/n), whose targets round to within its entries' targets.
  const std::size_t cells = guide_.size() - 1;
  std::size_t k = u < 1.0 ? static_cast<std::size_t>(u * double(cells)) : cells - 1;  // u = 1, NaN: the last cell
  // A cell's entries are usually one or two breakpoints apart, where a
  // forward scan takes fewer steps than bisection; many zero-mass
  // breakpoints in one cell (the gaps between a lamp's lines) are bisected.
  const std::size_t lo = guide_[k], hi = std::min(guide_[k + 1] + 1, cdf_.size());
  std::size_t end = lo;
  if (hi - lo > 8) end = upperBoundIndex(target, lo, hi);
  else
    while (end < hi && !(target < cdf_[end])) ++end;
  std::size_t i = std::clamp<std::size_t>(end, 1, segment_.size()) - 1;
  while (i > 0 && cdf_[i + 1] <= cdf_[i]) --i;  // only reachable for u == 1
  return i;
}

double PiecewiseQuadraticDistribution::sample(double u) const { return sampleWithPdf(u).x; }

PiecewiseQuadraticDistribution::Sample PiecewiseQuadraticDistribution::sampleWithPdf(double u) const {
  Sample s;
  sampleIn<1>(&u, &s, false);
  return s;
}

namespace {

// The cubics of N lanes, one column per coefficient.
template <std::size_t N>
struct CubicColumns {
  alignas(32) double c0[N], c1[N], c2[N], halfC1[N], thirdC2[N], h[N], need[N], mass[N];
};

// Lanes [0, N) solved W at a time.
template <std::size_t W, std::size_t N>
[[gnu::always_inline]] inline void solveInGroups(const CubicColumns<N>& in, double* t) {
  using V = segment_inverse::Lanes<W>;
  static_assert(sizeof(V) == W * sizeof(double) && N % W == 0);
  using segment_inverse::load;
  for (std::size_t f = 0; f < N; f += W) {
    const segment_inverse::SegmentCdf<V> cubic{
        load<V>(in.c0 + f),      load<V>(in.c1 + f), load<V>(in.c2 + f),   load<V>(in.halfC1 + f),
        load<V>(in.thirdC2 + f), load<V>(in.h + f),  load<V>(in.need + f), load<V>(in.mass + f)};
    segment_inverse::store(segment_inverse::solve(cubic), t + f);
  }
}

// Lanes solved in pairs (SSE2, the baseline x86-64 build): where there is
// AVX2, four lanes take sampleFourAvx2 instead, search and all.
template <std::size_t N>
void solveLanes(const CubicColumns<N>& in, double* t) {
  if constexpr (N % 2 == 0) solveInGroups<2>(in, t);
  else solveInGroups<1>(in, t);
}

}  // namespace

// The inversions of N values at once: each lane's segment is found on its
// own, then the cubics of all N are solved side by side in vector lanes
// (segment_cdf_inverse.h), each lane bit for bit as it would be alone.
// Four lanes with AVX2 do the search and the end point in vectors too.
template <std::size_t N>
void PiecewiseQuadraticDistribution::sampleIn(const double* u, Sample* out, bool baseline) const {
  if constexpr (N == 4)
    if (fourLanesAvx2_ && !baseline) return sampleFourAvx2(u, out);
  std::size_t seg[N];
  CubicColumns<N> cubic;
  for (std::size_t j = 0; j < N; ++j) {
    const std::size_t i = seg[j] = sampledSegment(u[j]);
    const Segment& s = segment_[i];
    cubic.c0[j] = s.c0, cubic.c1[j] = s.c1, cubic.c2[j] = s.c2;
    cubic.halfC1[j] = s.halfC1, cubic.thirdC2[j] = s.thirdC2, cubic.h[j] = s.h;
    cubic.need[j] = targetMass(u[j]) - cdf_[i];
    cubic.mass[j] = cdf_[i + 1] - cdf_[i];
  }
  alignas(32) double t[N];
  solveLanes(cubic, t);
  for (std::size_t j = 0; j < N; ++j) out[j] = pointIn(seg[j], std::clamp(t[j], 0.0, 1.0));
}

template void PiecewiseQuadraticDistribution::sampleIn<1>(const double*, Sample*, bool) const;
#if PHOSPHOR_LANES != 1
template void PiecewiseQuadraticDistribution::sampleIn<PHOSPHOR_LANES>(const double*, Sample*, bool) const;
#endif

PiecewiseQuadraticDistribution::Sample PiecewiseQuadraticDistribution::pointIn(std::size_t i, double t) const {
  const double h = segment_[i].h;
  double x = x_[i] + t * h;
  // The density of a segment with mass vanishes at most at its ends (the
  // foot of a line), and u = 0, or a u on a segment boundary, inverts to
  // there, or so near that x rounds onto the end (found by the CSV fuzzer).
  // The caller divides by the pdf, so step just inside: the mass moved is
  // that of a single u value.
  // pdf(x) searches for the segment holding x: this one, unless x fell on
  // its end (t = 1), which then belongs to the next.
  double p = x < x_[i + 1] ? density(i, x) : pdf(x);
  if (!(p > 0.0)) {
    for (double step = 0x1p-30; step <= 0.5; step *= 2.0) {
      double inside = x_[i] + (t < 0.5 ? step : 1.0 - step) * h;
      if (inside > x_[i] && inside < x_[i + 1] && density(i, inside) > 0.0) return {inside, density(i, inside)};
    }
  }
  return {x, p};
}

}  // namespace phosphor
