#pragma once
// A measured spectrum: values at strictly increasing wavelengths in nm.
//
// Evaluation contract (DESIGN.md §1): linear interpolation between the table's
// own samples, and exactly zero outside [minLambda(), maxLambda()]. A table is
// never resampled; products and integrals are computed exactly over the union
// of breakpoints (spectrum_integral.h).

#include <algorithm>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace phosphor {

class SpectrumTable {
 public:
  SpectrumTable() = default;

  // Throws std::invalid_argument unless: same length, at least two samples,
  // wavelengths finite, positive and strictly increasing, values finite.
  // Parsers check first and report file and line (spectrum_csv.h); this is
  // the last line of defence for tables built in code.
  SpectrumTable(std::vector<double> lambda, std::vector<double> value, std::string name);

  // A flat table with the given value on [lo, hi].
  static SpectrumTable constant(double value, double lo, double hi, std::string name);

  // Inline: called per lane at every vertex, and the loop over lanes then
  // shares the table's checks and addresses.
  double eval(double lambda) const { return value(locate(lambda)); }

  // eval() in two steps, for tables that share one wavelength grid (the
  // CIE observer's X, Y, Z): locate λ once on any of them, then value() of
  // each gives exactly its eval(λ).
  struct Position {
    std::size_t i = 0;  // interval [i - 1, i]; 0 outside the table (value 0)
    double t = 0.0;
  };
  Position locate(double lambda) const {
    if (!(lambda >= minLambdaOrNaN_ && lambda <= maxLambdaOrNaN_)) return {};  // also NaN, and an empty table
    std::size_t last = lambda_.size() - 1, i;
    if (uniform_) {
      // λ − min ≥ 0 here, so the signed conversion (cheaper than unsigned) is exact.
      auto cell = static_cast<std::size_t>(static_cast<long long>((lambda - lambda_.front()) * inverseStep_));
      i = std::min<std::size_t>(cell + 1, last);
      // Rounding can land one interval off; step back or forward to the one
      // binary search would find (the first sample strictly greater).
      if (i > 1 && lambda < lambda_[i - 1]) --i;
      else if (i < last && lambda >= lambda_[i]) ++i;
    } else {
      i = std::min<std::size_t>(std::upper_bound(lambda_.begin(), lambda_.end(), lambda) - lambda_.begin(), last);
    }
    double x0 = lambda_[i - 1], x1 = lambda_[i];
    return {i, (lambda - x0) / (x1 - x0)};
  }
  double value(const Position& p) const {
    return p.i == 0 ? 0.0 : value_[p.i - 1] + p.t * (value_[p.i] - value_[p.i - 1]);
  }

  // The grid's shape, for the lanes' lookups (spectrum_table_lanes.h).
  bool uniformGrid() const { return uniform_; }
  double inverseStep() const { return inverseStep_; }

  double minLambda() const { return lambda_.front(); }
  double maxLambda() const { return lambda_.back(); }
  std::size_t size() const { return lambda_.size(); }
  bool empty() const { return lambda_.empty(); }
  std::span<const double> wavelengths() const { return lambda_; }
  std::span<const double> values() const { return value_; }
  double maxValue() const;
  double minValue() const;
  const std::string& name() const { return name_; }

  SpectrumTable scaled(double factor) const;

 private:
  std::vector<double> lambda_;
  std::vector<double> value_;
  std::string name_;
  // Most measured tables are uniformly sampled (1 nm, 5 nm): eval then finds
  // its interval in O(1) instead of by binary search. The interval and the
  // interpolation are the same either way, so the value is too.
  bool uniform_ = false;
  double inverseStep_ = 0.0;
  // The table's range for locate(); NaN for an empty table, which no λ is within.
  double minLambdaOrNaN_ = std::numeric_limits<double>::quiet_NaN();
  double maxLambdaOrNaN_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace phosphor
