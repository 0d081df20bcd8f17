#pragma once
// `phosphor compare IMAGE.exr REFERENCE.exr [--json]`: error metrics of an
// image against a reference, on luminance (the Y channel, or the channel
// named by --channel) and on every channel the two share:
//
//   relMSE = mean((I − R)² / (R² + 0.01))   relative MSE, as in the CMIS paper
//   MSE    = mean((I − R)²)
//   SMAPE  = mean(|I − R| / (|I| + |R| + 0.01))   (in [0, 1])
//   MAPE   = mean(|I − R| / (|R| + 0.01))
//
// plus the count of non-finite pixels. Images of different size, or without
// a shared channel, are an error naming both files.

#include <string>

namespace phosphor {

int runCompare(const std::string& image, const std::string& reference, const std::string& channel, bool json);

}  // namespace phosphor
