#pragma once
// Exact integrals of products of spectrum tables.
//
// On each interval between consecutive breakpoints of the union of the
// factors' wavelengths, every factor is linear (or identically zero), so a
// product of k factors is a polynomial of degree k. Three-point Gauss-Legendre
// quadrature is exact up to degree 5 and uses interior nodes only, so the
// jumps where a table's support ends never need special handling. Everything
// is in double precision.

#include <initializer_list>
#include <span>
#include <vector>

#include "spectrum_table.h"

namespace phosphor {

inline constexpr int kMaxExactFactors = 5;

// ∫ Π_i factors[i](λ) dλ over all λ, exactly. Throws std::invalid_argument for
// zero or more than kMaxExactFactors factors.
double integrateProduct(std::span<const SpectrumTable* const> factors);
double integrateProduct(std::initializer_list<const SpectrumTable*> factors);

inline double integrate(const SpectrumTable& a) { return integrateProduct({&a}); }
inline double integrateProduct(const SpectrumTable& a, const SpectrumTable& b) {
  return integrateProduct({&a, &b});
}
inline double integrateProduct(const SpectrumTable& a, const SpectrumTable& b,
                               const SpectrumTable& c) {
  return integrateProduct({&a, &b, &c});
}

// Sorted union of the tables' wavelengths restricted to [lo, hi], with lo and
// hi themselves included when lo < hi.
std::vector<double> unionBreakpoints(std::span<const SpectrumTable* const> tables, double lo,
                                     double hi);

}  // namespace phosphor
