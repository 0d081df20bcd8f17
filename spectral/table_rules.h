#pragma once
// The rules every tabulated spectrum's rows obey, wherever the table is
// written: CSV files (spectrum_csv) and inline tables in scene files
// (core/scene/spectrum_value). Each check returns why a row breaks a rule, or an
// empty string; the caller adds the file, line and column.

#include <optional>
#include <string>
#include <string_view>

namespace phosphor {

// The longest wavelength a table may list (1 mm), and the least spacing of
// its rows, in nm.
inline constexpr double kMaxWavelengthNm = 1.0e6;
inline constexpr double kMinWavelengthStepNm = 1.0e-6;

// `text` is the number as the user wrote it; `previous` the row before's.
std::string wavelengthProblem(double lambda, std::string_view text, std::optional<double> previous);
// A table's values: not negative unless allowed, not subnormal, and at
// most kMaxTableValue in magnitude.
inline constexpr double kMaxTableValue = 1.0e30;
std::string valueProblem(double value, std::string_view text, bool allowNegative);

}  // namespace phosphor
