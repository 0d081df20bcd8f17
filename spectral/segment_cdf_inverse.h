#pragma once
// The inversion of one quadratic segment's CDF, written once for a single
// double and for a vector of them (GCC and Clang vector extensions), so a
// path's lanes are inverted side by side in vector registers. Each step is
// an IEEE operation that is correctly rounded however wide (+, −, ×, ÷, √,
// comparisons), nothing is contracted into a fused multiply-add (the files
// that include this are compiled with -ffp-contract=off), and a lane
// that has converged keeps its value while the others go on: every lane gets
// bit for bit what the single double would.

#include <cmath>
#include <cstddef>
#include <cstring>

namespace phosphor::segment_inverse {

// N lanes of doubles: a plain double for one, a vector for more. Each
// width is spelled out: GCC drops vector_size from a type whose size
// depends on a template parameter.
template <std::size_t N>
struct LanesOf;
template <>
struct LanesOf<1> {
  using type = double;
};
template <>
struct LanesOf<2> {
  using type = double __attribute__((vector_size(16)));
};
template <>
struct LanesOf<4> {
  using type = double __attribute__((vector_size(32)));
};
template <>
struct LanesOf<8> {
  using type = double __attribute__((vector_size(64)));
};
template <std::size_t N>
using Lanes = typename LanesOf<N>::type;

template <class V>
[[gnu::always_inline]] inline V load(const double* x) {
  static_assert(sizeof(V) % sizeof(double) == 0);
  V v;
  std::memcpy(&v, x, sizeof v);
  return v;
}
template <class V>
[[gnu::always_inline]] inline void store(const V& v, double* x) {
  std::memcpy(x, &v, sizeof v);
}

// What one lane knows of its segment: the density c0 + c1 t + c2 t² on
// t ∈ [0, 1] (unnormalised), its CDF's coefficients c1 / 2 and c2 / 3, the
// segment's width h, the mass to reach within it and the segment's mass.
template <class V>
struct SegmentCdf {
  V c0, c1, c2, halfC1, thirdC2, h, need, mass;
};

// The helpers below have one overload for a double and one for a vector:
// a vector's comparison is a vector of all-ones or zero lanes, a double's
// a bool, and `m ? a : b` picks lane by lane in both.
[[gnu::always_inline]] inline bool anyLane(bool m) { return m; }
template <class M>
[[gnu::always_inline]] inline bool anyLane(M m) {
  bool any = false;
  for (std::size_t j = 0; j < sizeof(M) / sizeof(m[0]); ++j) any |= m[j] != 0;
  return any;
}

[[gnu::always_inline]] inline double squareRoot(double x) { return std::sqrt(x); }
template <class V>
[[gnu::always_inline]] inline V squareRoot(V x) {
  for (std::size_t j = 0; j < sizeof(V) / sizeof(double); ++j) x[j] = std::sqrt(x[j]);
  return x;
}

// std::max(0.0, x) and std::clamp(x, lo, hi), with their answers for NaN.
template <class V>
[[gnu::always_inline]] inline V maxWithZero(V x) {
  return V{} < x ? x : V{};
}
template <class V>
[[gnu::always_inline]] inline V clampTo(V x, double lo, double hi) {
  const V vlo = V{} + lo, vhi = V{} + hi;
  return x < vlo ? vlo : (vhi < x ? vhi : x);
}
template <class V>
[[gnu::always_inline]] inline V magnitude(V x) {
  return x < V{} ? -x : x;
}
// a && b and a && !b of two masks (a vector's ~ would not negate a bool).
[[gnu::always_inline]] inline bool both(bool a, bool b) { return a && b; }
[[gnu::always_inline]] inline bool butNot(bool a, bool b) { return a && !b; }
template <class M>
[[gnu::always_inline]] inline M both(M a, M b) {
  return a & b;
}
template <class M>
[[gnu::always_inline]] inline M butNot(M a, M b) {
  return a & ~b;
}

// The segment's unnormalised CDF from its start to t: the distribution's
// cumulative table (cdf()) and the solve below evaluate the same expression.
template <class V>
[[gnu::always_inline]] inline V cdfAt(V h, V c0, V halfC1, V thirdC2, V t) {
  return h * t * (c0 + t * (halfC1 + t * thirdC2));
}

// t ∈ [0, 1] with h · t · (c0 + t (c1/2 + t c2/3)) = need: a monotone cubic,
// solved by Newton's method safeguarded by bisection.
template <class V>
[[gnu::always_inline]] inline V solve(const SegmentCdf<V>& s) {
  // Start from the exact inverse for the linear density through the
  // segment's end values, c0 t + (f1 − c0) t²/2 = u (c0 + f1)/2, written in
  // the form that is stable as f1 → c0: usually one or two Newton steps
  // remain.
  const V share = s.need / s.mass;
  const V f1 = maxWithZero(s.c0 + s.c1 + s.c2);
  const V linearTarget = clampTo(share, 0.0, 1.0) * 0.5 * (s.c0 + f1);
  const V a = 0.5 * (f1 - s.c0);
  const V root = squareRoot(maxWithZero(s.c0 * s.c0 + 4.0 * a * linearTarget));
  V t = s.c0 + root > 0.0 ? clampTo(2.0 * linearTarget / (s.c0 + root), 0.0, 1.0) : share;
  V lo = V{}, hi = V{} + 1.0;
  // Stop once t is known to 1e-12 of the interval (far below a wavelength's
  // float resolution) or the CDF is matched to 1e-13 of the interval's
  // mass; near a zero of the density (the foot of a line) Newton slows
  // down and bisection carries on.
  const V tolerance = 1e-13 * s.mass;
  auto searching = lo < hi;  // every lane
  for (int iter = 0; iter < 64; ++iter) {
    const V g = cdfAt(s.h, s.c0, s.halfC1, s.thirdC2, t) - s.need;
    searching = butNot(searching, magnitude(g) <= tolerance);
    const auto above = g > 0.0;
    hi = both(searching, above) ? t : hi;
    lo = butNot(searching, above) ? t : lo;
    searching = butNot(searching, hi - lo <= 1e-12);
    if (!anyLane(searching)) break;
    const V dg = s.h * (s.c0 + t * (s.c1 + t * s.c2));
    const V mid = 0.5 * (lo + hi);
    const V next = dg > 0.0 ? t - g / dg : mid;
    t = searching ? (both(next > lo, next < hi) ? next : mid) : t;
  }
  return t;
}

}  // namespace phosphor::segment_inverse
