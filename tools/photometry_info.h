#pragma once
// `phosphor info FILE.ies` / `FILE.ldt`: what a lighting designer checks
// in a luminaire's photometric file before using it.

#include <string>

namespace phosphor {

// Prints format, type, symmetry, angle counts, rated and integrated flux
// and their ratio, the peak and the luminous opening. Returns 0; bad files
// throw InputError naming the line.
int describePhotometry(const std::string& path);

}  // namespace phosphor
