#include "piecewise_quadratic_distribution.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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
  // A power of two cells, so that k / size and u · size are exact.
  std::size_t cells = 1;
  while (cells < segment_.size() && cells < 4096) cells *= 2;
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
  return s.h * t * (s.c0 + t * (s.halfC1 + t * s.thirdC2));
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
  std::size_t end = upperBoundIndex(target, guide_[k], std::min(guide_[k + 1] + 1, cdf_.size()));
  std::size_t i = std::clamp<std::size_t>(end, 1, segment_.size()) - 1;
  while (i > 0 && cdf_[i + 1] <= cdf_[i]) --i;  // only reachable for u == 1
  return i;
}

double PiecewiseQuadraticDistribution::sample(double u) const { return sampleWithPdf(u).x; }

PiecewiseQuadraticDistribution::Sample PiecewiseQuadraticDistribution::sampleWithPdf(double u) const {
  Sample s;
  sampleIn<1>(&u, &s);
  return s;
}

// The inversions of N values at once, in lockstep: each goes through
// exactly the steps it would alone (so the results are the same bit for
// bit), but their Newton iterations interleave, and the processor overlaps
// N chains of dependent divisions instead of waiting on one.
template <std::size_t N>
void PiecewiseQuadraticDistribution::sampleIn(const double* u, Sample* out) const {
  std::size_t seg[N];
  double need[N], mass[N], lo[N], hi[N], t[N];
  bool searching[N];
  for (std::size_t j = 0; j < N; ++j) {
    const std::size_t i = seg[j] = sampledSegment(u[j]);
    need[j] = targetMass(u[j]) - cdf_[i];
    mass[j] = cdf_[i + 1] - cdf_[i];
    // Start from the exact inverse for the linear density through the
    // segment's end values, c0 t + (f1 − c0) t²/2 = u (c0 + f1)/2, written
    // in the form that is stable as f1 → c0: usually one or two Newton
    // steps remain.
    const Segment& s = segment_[i];
    double f1 = std::max(0.0, s.c0 + s.c1 + s.c2);
    double linearTarget = std::clamp(need[j] / mass[j], 0.0, 1.0) * 0.5 * (s.c0 + f1);
    double a = 0.5 * (f1 - s.c0);
    double root = std::sqrt(std::max(0.0, s.c0 * s.c0 + 4.0 * a * linearTarget));
    t[j] = s.c0 + root > 0.0 ? std::clamp(2.0 * linearTarget / (s.c0 + root), 0.0, 1.0) : need[j] / mass[j];
    lo[j] = 0.0, hi[j] = 1.0;
    searching[j] = true;
  }
  // Solve segmentCdf(i, t) = need for t in [0, 1]: a monotone cubic, so
  // Newton steps safeguarded by bisection. Stop once t is known to 1e-12 of
  // the interval (far below a wavelength's float resolution) or the CDF is
  // matched to 1e-13 of the interval's mass; near a zero of the density
  // (the foot of a line) Newton slows down and bisection carries on.
  for (int iter = 0; iter < 64; ++iter) {
    bool any = false;
    for (std::size_t j = 0; j < N; ++j) {
      if (!searching[j]) continue;
      const Segment& s = segment_[seg[j]];
      double g = segmentCdf(seg[j], t[j]) - need[j];
      if (std::abs(g) <= 1e-13 * mass[j]) { searching[j] = false; continue; }
      if (g > 0.0) hi[j] = t[j]; else lo[j] = t[j];
      if (hi[j] - lo[j] <= 1e-12) { searching[j] = false; continue; }
      double dg = s.h * (s.c0 + t[j] * (s.c1 + t[j] * s.c2));
      double next = dg > 0.0 ? t[j] - g / dg : 0.5 * (lo[j] + hi[j]);
      t[j] = next > lo[j] && next < hi[j] ? next : 0.5 * (lo[j] + hi[j]);
      any = true;
    }
    if (!any) break;
  }
  for (std::size_t j = 0; j < N; ++j) out[j] = pointIn(seg[j], std::clamp(t[j], 0.0, 1.0));
}

template void PiecewiseQuadraticDistribution::sampleIn<1>(const double*, Sample*) const;
#if PHOSPHOR_LANES != 1
template void PiecewiseQuadraticDistribution::sampleIn<PHOSPHOR_LANES>(const double*, Sample*) const;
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
