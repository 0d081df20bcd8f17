#include "spectrum_table_lanes.h"

#include "cpu_features.h"

#if PHOSPHOR_LANES == 4 && (defined(__x86_64__) || defined(__i386__))
#include <immintrin.h>
#define PHOSPHOR_LANE_LOOKUPS_AVX2 1
#else
#define PHOSPHOR_LANE_LOOKUPS_AVX2 0
#endif

namespace phosphor {
namespace {

void evalEach(const SpectrumTable& table, const std::array<double, kLanes>& lambda, std::array<double, kLanes>& out) {
  for (int j = 0; j < kLanes; ++j) out[j] = table.eval(lambda[j]);
}

void locateEach(const SpectrumTable& table, const std::array<double, kLanes>& lambda,
                const std::array<bool, kLanes>& live, LanePositions& at) {
  for (int j = 0; j < kLanes; ++j) {
    const SpectrumTable::Position p = live[j] ? table.locate(lambda[j]) : SpectrumTable::Position{};
    at.i[j] = static_cast<std::int64_t>(p.i), at.t[j] = p.t;
  }
}

void valueEach(const SpectrumTable& table, const LanePositions& at, std::array<double, kLanes>& out) {
  for (int j = 0; j < kLanes; ++j)
    out[j] = table.value({static_cast<std::size_t>(at.i[j]), at.t[j]});
}

#if PHOSPHOR_LANE_LOOKUPS_AVX2

// Each step is the scalar code's operation on four lanes, in its order
// (SpectrumTable::locate, value): −, ×, truncation, the one step back or
// forward, then (λ − x0) / (x1 − x0) and v0 + t (v1 − v0). This target has
// no fused multiply-add, so nothing fuses and every lane is bit for bit
// the scalar result. Lanes outside the table read samples 0 and 1 (any
// valid pair) and are masked to 0.

// locate() on a uniform grid for the lanes in `want` (all ones or zero
// per lane); the others get i = 0.
[[gnu::target("avx2")]] void locateFourAvx2(const SpectrumTable& table, const double* lambda, __m256d want,
                                            __m256i& index, __m256d& t) {
  const double* x = table.wavelengths().data();
  const auto last = static_cast<long long>(table.size() - 1);
  const __m256d l = _mm256_loadu_pd(lambda);
  const __m256d inside = _mm256_and_pd(
      want, _mm256_and_pd(_mm256_cmp_pd(l, _mm256_set1_pd(table.minLambda()), _CMP_GE_OQ),
                          _mm256_cmp_pd(l, _mm256_set1_pd(table.maxLambda()), _CMP_LE_OQ)));
  const __m256i in = _mm256_castpd_si256(inside);
  // λ − min ≥ 0 inside; outside lanes convert 0 instead of NaN or a
  // negative number.
  const __m256d cellReal =
      _mm256_and_pd(inside, _mm256_mul_pd(_mm256_sub_pd(l, _mm256_set1_pd(x[0])), _mm256_set1_pd(table.inverseStep())));
  __m256i i = _mm256_add_epi64(_mm256_cvtepi32_epi64(_mm256_cvttpd_epi32(cellReal)), _mm256_set1_epi64x(1));
  const __m256i lastV = _mm256_set1_epi64x(last);
  i = _mm256_blendv_epi8(i, lastV, _mm256_cmpgt_epi64(i, lastV));  // min(cell + 1, last)
  const __m256i one = _mm256_set1_epi64x(1);
  __m256d x0 = _mm256_i64gather_pd(x, _mm256_sub_epi64(i, one), 8), x1 = _mm256_i64gather_pd(x, i, 8);
  // Rounding can land one interval off: one step back, or else forward.
  const __m256i back = _mm256_and_si256(_mm256_cmpgt_epi64(i, one),
                                        _mm256_castpd_si256(_mm256_cmp_pd(l, x0, _CMP_LT_OQ)));
  const __m256i forward = _mm256_andnot_si256(
      back, _mm256_and_si256(_mm256_cmpgt_epi64(lastV, i), _mm256_castpd_si256(_mm256_cmp_pd(l, x1, _CMP_GE_OQ))));
  const __m256i moved = _mm256_and_si256(_mm256_or_si256(back, forward), in);
  if (!_mm256_testz_si256(moved, moved)) {
    i = _mm256_sub_epi64(_mm256_add_epi64(i, _mm256_and_si256(back, in)), _mm256_and_si256(forward, in));
    x0 = _mm256_i64gather_pd(x, _mm256_sub_epi64(i, one), 8), x1 = _mm256_i64gather_pd(x, i, 8);
  }
  t = _mm256_and_pd(inside, _mm256_div_pd(_mm256_sub_pd(l, x0), _mm256_sub_pd(x1, x0)));
  index = _mm256_and_si256(i, in);
}

// value() at four positions; i = 0 gives 0.
[[gnu::target("avx2")]] __m256d valueFourAvx2(const SpectrumTable& table, __m256i index, __m256d t) {
  const double* v = table.values().data();
  const __m256i outside = _mm256_cmpeq_epi64(index, _mm256_setzero_si256());
  const __m256i one = _mm256_set1_epi64x(1);
  const __m256i safe = _mm256_blendv_epi8(index, one, outside);
  const __m256d v0 = _mm256_i64gather_pd(v, _mm256_sub_epi64(safe, one), 8), v1 = _mm256_i64gather_pd(v, safe, 8);
  const __m256d value = _mm256_add_pd(v0, _mm256_mul_pd(t, _mm256_sub_pd(v1, v0)));
  return _mm256_andnot_pd(_mm256_castsi256_pd(outside), value);
}

[[gnu::target("avx2")]] void evalFourAvx2(const SpectrumTable& table, const double* lambda, double* out) {
  __m256i index;
  __m256d t;
  locateFourAvx2(table, lambda, _mm256_castsi256_pd(_mm256_set1_epi64x(-1)), index, t);
  _mm256_storeu_pd(out, valueFourAvx2(table, index, t));
}

[[gnu::target("avx2")]] void locateFourAvx2(const SpectrumTable& table, const double* lambda, const bool* live,
                                            LanePositions& at) {
  const __m256i want = _mm256_sub_epi64(_mm256_setzero_si256(),
                                        _mm256_set_epi64x(live[3], live[2], live[1], live[0]));
  __m256i index;
  __m256d t;
  locateFourAvx2(table, lambda, _mm256_castsi256_pd(want), index, t);
  _mm256_store_si256(reinterpret_cast<__m256i*>(at.i.data()), index);
  _mm256_store_pd(at.t.data(), t);
}

[[gnu::target("avx2")]] void valueFourAvx2(const SpectrumTable& table, const LanePositions& at, double* out) {
  const __m256i index = _mm256_load_si256(reinterpret_cast<const __m256i*>(at.i.data()));
  _mm256_storeu_pd(out, valueFourAvx2(table, index, _mm256_load_pd(at.t.data())));
}

// Namespace scope, not a function's static: a lookup then tests a plain
// flag instead of a guard first.
bool laneVectors = cpuHasAvx2();
bool& vectorised() { return laneVectors; }

// The vector locate converts the cell to 32 bits and needs a uniform grid.
bool vectorGrid(const SpectrumTable& table) {
  return table.uniformGrid() && table.size() >= 2 && table.size() < (std::size_t(1) << 30);
}

#endif

}  // namespace

void evalLanes(const SpectrumTable& table, const std::array<double, kLanes>& lambda, std::array<double, kLanes>& out) {
#if PHOSPHOR_LANE_LOOKUPS_AVX2
  if (vectorised() && vectorGrid(table)) return evalFourAvx2(table, lambda.data(), out.data());
#endif
  evalEach(table, lambda, out);
}

void locateLanes(const SpectrumTable& table, const std::array<double, kLanes>& lambda,
                 const std::array<bool, kLanes>& live, LanePositions& at) {
#if PHOSPHOR_LANE_LOOKUPS_AVX2
  if (vectorised() && vectorGrid(table)) return locateFourAvx2(table, lambda.data(), live.data(), at);
#endif
  locateEach(table, lambda, live, at);
}

void valueLanes(const SpectrumTable& table, const LanePositions& at, std::array<double, kLanes>& out) {
#if PHOSPHOR_LANE_LOOKUPS_AVX2
  if (vectorised() && !table.empty()) return valueFourAvx2(table, at, out.data());
#endif
  valueEach(table, at, out);
}

bool laneLookupsVectorised() {
#if PHOSPHOR_LANE_LOOKUPS_AVX2
  return vectorised();
#else
  return false;
#endif
}

void setLaneLookupsScalarOnly(bool scalarOnly) {
#if PHOSPHOR_LANE_LOOKUPS_AVX2
  vectorised() = !scalarOnly && cpuHasAvx2();
#else
  (void)scalarOnly;
#endif
}

}  // namespace phosphor
