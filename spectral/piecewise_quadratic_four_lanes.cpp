// A path's four wavelengths drawn from a piecewise-quadratic pdf in AVX2
// vectors: the guide-table search, the segment's cubic, its inversion and
// the pdf at the point, each lane bit for bit what sampleIn<1> gives it.
//
// Why: lane by lane, the search and the point's pdf (scalar code between
// the vector solves) were the largest part of what cmis's four lanes cost
// over one (docs/performance.md). Every step here is the scalar code's IEEE
// operation in its order, and this file is compiled without contraction
// into fused multiply-adds, so no lane's bits change. The search result is
// an integer, the first index in the guide cell whose cumulative mass
// exceeds the target: the lanes bisect for it (the scalar code scans
// forward in narrow cells), which finds the same index. A lane the vector
// code does not cover (u outside [0, 1), a point that rounded onto its
// segment's end or onto a zero of the density) is redone by sampleIn<1>.

#include <cstddef>
#include <cstdint>

#include "piecewise_quadratic_distribution.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>

#include "cpu_features.h"
#include "segment_cdf_inverse.h"
#define PHOSPHOR_QUADRATIC_FOUR_LANES_AVX2 1
#else
#define PHOSPHOR_QUADRATIC_FOUR_LANES_AVX2 0
#endif

namespace phosphor {

#if PHOSPHOR_QUADRATIC_FOUR_LANES_AVX2

namespace {

using Vec = segment_inverse::Lanes<4>;

// Signed 64-bit min and max (AVX2 has only the comparison).
[[gnu::target("avx2"), gnu::always_inline]] inline __m256i min64(__m256i a, __m256i b) {
  return _mm256_blendv_epi8(a, b, _mm256_cmpgt_epi64(a, b));
}
[[gnu::target("avx2"), gnu::always_inline]] inline __m256i max64(__m256i a, __m256i b) {
  return _mm256_blendv_epi8(a, b, _mm256_cmpgt_epi64(b, a));
}

// The double at byte `offset` of each lane's record, records six doubles apart.
[[gnu::target("avx2"), gnu::always_inline]] inline __m256d gatherField(const char* records, std::size_t offset,
                                                                       __m256i sixfold) {
  return _mm256_i64gather_pd(reinterpret_cast<const double*>(records + offset), sixfold, 8);
}

// What the lanes' inversion reads, gathered, and what it writes.
struct FourSegments {
  alignas(32) double c0[4], c1[4], c2[4], halfC1[4], thirdC2[4], h[4], need[4], mass[4], x0[4], x1[4];
};
struct FourPoints {
  alignas(32) double x[4], pdf[4];
};

// The cubics solved, then pointIn's point and density(i, x), for four
// lanes. The vectors stay inside this function, which has no target of its
// own: clang rejects passing a 256-bit vector between a function of the
// AVX2 target and one without (segment_cdf_inverse.h's helpers).
[[gnu::always_inline]] inline void invertFour(const FourSegments& in, double integral, FourPoints& out) {
  using segment_inverse::load;
  const segment_inverse::SegmentCdf<Vec> cubic{load<Vec>(in.c0),      load<Vec>(in.c1), load<Vec>(in.c2),
                                               load<Vec>(in.halfC1), load<Vec>(in.thirdC2), load<Vec>(in.h),
                                               load<Vec>(in.need),   load<Vec>(in.mass)};
  const Vec t = segment_inverse::clampTo(segment_inverse::solve(cubic), 0.0, 1.0);
  const Vec x0 = load<Vec>(in.x0), x1 = load<Vec>(in.x1);
  const Vec x = x0 + t * cubic.h;
  const Vec local = (x - x0) / (x1 - x0);
  const Vec p = segment_inverse::maxWithZero(cubic.c0 + local * (cubic.c1 + local * cubic.c2)) / integral;
  segment_inverse::store(x, out.x);
  segment_inverse::store(p, out.pdf);
}

}  // namespace

const bool PiecewiseQuadraticDistribution::fourLanesAvx2_ = cpuHasAvx2();

[[gnu::target("avx2")]] void PiecewiseQuadraticDistribution::sampleFourAvx2(const double* u, Sample* out) const {
  const __m256i one = _mm256_set1_epi64x(1);
  const __m256d uv = _mm256_loadu_pd(u);
  // u in [0, 1) (not NaN); the other lanes go on at u = 0 and are redone.
  const __m256d ordinary = _mm256_and_pd(_mm256_cmp_pd(uv, _mm256_setzero_pd(), _CMP_GE_OQ),
                                         _mm256_cmp_pd(uv, _mm256_set1_pd(1.0), _CMP_LT_OQ));
  const __m256d us = _mm256_and_pd(uv, ordinary);

  // targetMass(u) and the guide cell (sampledSegment): u · integral_ is
  // positive or +0, so max picks what std::max does.
  const __m256d target =
      _mm256_max_pd(_mm256_mul_pd(us, _mm256_set1_pd(integral_)), _mm256_set1_pd(0x1p-60 * integral_));
  const std::size_t cells = guide_.size() - 1;  // at most 16384: the cell fits 32 bits
  const __m128i cell = _mm256_cvttpd_epi32(_mm256_mul_pd(us, _mm256_set1_pd(double(cells))));
  const auto* guide = reinterpret_cast<const long long*>(guide_.data());
  static_assert(sizeof(std::size_t) == sizeof(long long));
  __m256i lo = _mm256_i32gather_epi64(guide, cell, 8);
  __m256i hi = _mm256_i32gather_epi64(guide, _mm_add_epi32(cell, _mm_set1_epi32(1)), 8);
  hi = min64(_mm256_add_epi64(hi, one), _mm256_set1_epi64x(static_cast<long long>(cdf_.size())));

  // The first index in [lo, hi) whose cdf_ exceeds the target, or hi.
  const double* cdf = cdf_.data();
  for (;;) {
    const __m256i open = _mm256_cmpgt_epi64(hi, lo);
    if (_mm256_testz_si256(open, open)) break;
    const __m256i mid = _mm256_add_epi64(lo, _mm256_srli_epi64(_mm256_sub_epi64(hi, lo), 1));
    const __m256d atMid = _mm256_mask_i64gather_pd(_mm256_setzero_pd(), cdf, mid, _mm256_castsi256_pd(open), 8);
    const __m256i below = _mm256_castpd_si256(_mm256_cmp_pd(target, atMid, _CMP_LT_OQ));
    hi = _mm256_blendv_epi8(hi, mid, _mm256_and_si256(open, below));
    lo = _mm256_blendv_epi8(lo, _mm256_add_epi64(mid, one), _mm256_andnot_si256(below, open));
  }
  const __m256i last = _mm256_set1_epi64x(static_cast<long long>(segment_.size()));
  const __m256i i = _mm256_sub_epi64(min64(max64(lo, one), last), one);  // the segment the search ends
  const __m256i next = _mm256_add_epi64(i, one);
  const __m256d cdf0 = _mm256_i64gather_pd(cdf, i, 8), cdf1 = _mm256_i64gather_pd(cdf, next, 8);
  // The scalar code steps back from a zero-mass segment, which the search
  // ends on only where u · integral_ rounds to the whole mass. Such a lane
  // would solve 0 / 0 to NaN and fail the tests below; this one says why.
  const __m256d massless = _mm256_and_pd(_mm256_castsi256_pd(_mm256_cmpgt_epi64(i, _mm256_setzero_si256())),
                                         _mm256_cmp_pd(cdf1, cdf0, _CMP_LE_OQ));

  // The segments' coefficients: six doubles per segment, gathered by field.
  static_assert(sizeof(Segment) == 6 * sizeof(double));
  const __m256i six = _mm256_add_epi64(_mm256_slli_epi64(i, 2), _mm256_slli_epi64(i, 1));
  const auto* segments = reinterpret_cast<const char*>(segment_.data());
  FourSegments in;
  _mm256_store_pd(in.c0, gatherField(segments, offsetof(Segment, c0), six));
  _mm256_store_pd(in.c1, gatherField(segments, offsetof(Segment, c1), six));
  _mm256_store_pd(in.c2, gatherField(segments, offsetof(Segment, c2), six));
  _mm256_store_pd(in.halfC1, gatherField(segments, offsetof(Segment, halfC1), six));
  _mm256_store_pd(in.thirdC2, gatherField(segments, offsetof(Segment, thirdC2), six));
  _mm256_store_pd(in.h, gatherField(segments, offsetof(Segment, h), six));
  _mm256_store_pd(in.need, _mm256_sub_pd(target, cdf0));
  _mm256_store_pd(in.mass, _mm256_sub_pd(cdf1, cdf0));
  const __m256d x1 = _mm256_i64gather_pd(x_.data(), next, 8);
  _mm256_store_pd(in.x0, _mm256_i64gather_pd(x_.data(), i, 8));
  _mm256_store_pd(in.x1, x1);
  FourPoints point;
  invertFour(in, integral_, point);

  // pointIn(i, t) takes density(i, x) while x is inside the segment and
  // the density there is positive.
  const __m256d x = _mm256_load_pd(point.x), p = _mm256_load_pd(point.pdf);
  const __m256d inside = _mm256_cmp_pd(x, x1, _CMP_LT_OQ), positive = _mm256_cmp_pd(p, _mm256_setzero_pd(), _CMP_GT_OQ);
  const __m256d covered = _mm256_andnot_pd(massless, _mm256_and_pd(ordinary, _mm256_and_pd(inside, positive)));
  // out[j] = {x[j], p[j]}: pairs interleaved, two stores.
  static_assert(sizeof(Sample) == 2 * sizeof(double));
  const __m256d even = _mm256_unpacklo_pd(x, p), odd = _mm256_unpackhi_pd(x, p);  // lanes 0, 2 and 1, 3
  auto* pairs = reinterpret_cast<double*>(out);
  _mm256_storeu_pd(pairs, _mm256_permute2f128_pd(even, odd, 0x20));
  _mm256_storeu_pd(pairs + 4, _mm256_permute2f128_pd(even, odd, 0x31));
  const int coveredLanes = _mm256_movemask_pd(covered);
  if (coveredLanes != 0xF)
    for (int j = 0; j < 4; ++j)
      if (!(coveredLanes & (1 << j))) sampleIn<1>(u + j, out + j, false);
}

#else

const bool PiecewiseQuadraticDistribution::fourLanesAvx2_ = false;

void PiecewiseQuadraticDistribution::sampleFourAvx2(const double* u, Sample* out) const {
  for (int j = 0; j < 4; ++j) sampleIn<1>(u + j, out + j, false);
}

#endif

}  // namespace phosphor
