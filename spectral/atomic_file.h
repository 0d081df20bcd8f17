#pragma once
// Files written whole or not at all: to a temporary name in the same
// folder, then renamed over the final one, so that an interrupted run never
// leaves a truncated file where a complete one is expected.
//
// The temporary name is hidden and ends in neither the output's extension
// nor any other: ".NAME.tmp-PID" (out.exr -> .out.exr.tmp-4711). A run
// killed by SIGKILL leaves that file behind, but no glob for outputs
// (*.exr, *.png, *.json, *.csv) picks it up.

#include <filesystem>
#include <functional>
#include <string>

namespace phosphor {

// The temporary name beside `path` that writes to `path` go through.
std::filesystem::path temporaryPathFor(const std::filesystem::path& path);

// Calls write(temporary), which writes the whole file there or throws, and
// then moves the temporary over `path`. On any failure the temporary is
// removed; a failed move throws std::runtime_error naming `path`. The one
// copy of this dance for text, EXR and PNG files.
void writeThroughTemporary(const std::filesystem::path& path,
                           const std::function<void(const std::filesystem::path& temporary)>& write);

// Throws std::runtime_error naming the path when it cannot be written.
void writeTextAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace phosphor
