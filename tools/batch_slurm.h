#pragma once
// `phosphor batch --slurm`: DIR/batch.sbatch, an array of one task per job
// (and part), and DIR/report.sbatch, the report once they all finish;
// with --submit, both submitted with sbatch (the report after the array).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "batch_manifest.h"

namespace phosphor {

// Writes both scripts; returns batch.sbatch's path. `threads`: CPUs per task (default 2).
std::filesystem::path writeSlurmScript(const BatchManifest& m, std::size_t tasks, const std::filesystem::path& out,
                                       std::optional<int> threads);

// Submits the scripts in `out`; returns the array's and the report's job ids.
std::pair<std::string, std::string> submitSlurmScripts(const std::filesystem::path& out);

}  // namespace phosphor
