#pragma once
// Text files written whole or not at all: to a temporary name in the same
// folder, then renamed over the final one, so that an interrupted run never
// leaves a truncated report where a complete one is expected.

#include <filesystem>
#include <string>

namespace phosphor {

// Throws std::runtime_error naming the path when it cannot be written.
void writeTextAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace phosphor
