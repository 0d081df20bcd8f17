#include "table_rules.h"

#include <cmath>

#include "text.h"

namespace phosphor {

std::string wavelengthProblem(double lambda, std::string_view text, std::optional<double> previous) {
  std::string w = "wavelength " + std::string(text) + " nm";
  if (!(lambda > 0.0)) return w + " is not positive";
  // Past 1 mm the column is not in nanometres (hertz, say); such values
  // would also leave no room for the interpolation's arithmetic.
  if (lambda > kMaxWavelengthNm) return w + " is beyond 1 mm; is it in nm?";
  if (!previous) return {};
  if (!(lambda > *previous))
    return w + " is not greater than the previous one (" + formatNumber(*previous) +
           " nm): wavelengths must be strictly increasing";
  // Closer rows are a duplicate written with rounding noise, and leave the
  // interval no interior point for sampling to land on.
  if (lambda - *previous < kMinWavelengthStepNm)
    return w + " is less than 1e-6 nm after the previous one (" + formatNumber(*previous) + " nm): a duplicate?";
  return {};
}

std::string valueProblem(double value, std::string_view text, bool allowNegative) {
  if (value < 0.0 && !allowNegative)
    return "negative value " + std::string(text) + " where the quantity cannot be negative";
  // Found by the CSV fuzzer: a lamp of 1e-322 rendered black without a word.
  // Subnormals have too few significant bits for the photometric scaling.
  if (std::fpclassify(value) == FP_SUBNORMAL)
    return "value " + std::string(text) +
           " is below 2.2e-308 (a subnormal number, with too few digits to compute with); rescale the table";
  // Integrals over hundreds of nm times a CMF peak of ~2 must stay finite
  // (a table of 1e308 printed XYZ NaN): no measured spectrum nears 1e30.
  if (std::abs(value) > kMaxTableValue)
    return "value " + std::string(text) + " is beyond 1e30 in magnitude (integrals over it would overflow); rescale the table";
  return {};
}

}  // namespace phosphor
