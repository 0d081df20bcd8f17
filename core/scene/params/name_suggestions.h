#pragma once
// "Did you mean" for names typed into scene files: built-in spectra,
// sensors, materials.

#include <string>
#include <string_view>
#include <vector>

namespace phosphor {

// Candidates that look like `name`, ignoring case: within a small edit
// distance, or one a prefix of the other. Closest first, at most `limit`.
std::vector<std::string> similarNames(std::string_view name,
                                      const std::vector<std::string>& candidates,
                                      std::size_t limit = 5);

}  // namespace phosphor
