#pragma once
// The layout of a batch's output folder (batch_command.h): each job's
// folder and files, and the complete.json markers that say a job (or a
// part of one) finished with the inputs and outputs as they are now.
// Shared by the runs, the report and the Slurm tasks.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch_manifest.h"

namespace phosphor {

struct JobPaths {
  std::filesystem::path dir, scene, image, preview, falsecolor, sensors, complete;
};

// The manifest's jobs with their folder names made safe file names.
std::vector<BatchJob> jobsOf(const BatchManifest& m);
JobPaths pathsOf(const std::filesystem::path& out, const BatchJob& job);
std::filesystem::path partDir(const JobPaths& p, int part);
bool hasSensors(const BatchJob& job);

// A JSON file a batch wrote or reads (bounded, like every input).
nlohmann::json readJson(const std::filesystem::path& path);

// Whether the job's complete.json records its inputs and outputs as they
// are now (says why not, unless quiet).
bool isComplete(const BatchManifest& m, const BatchJob& job, const JobPaths& p, bool quiet);
// Writes the job's complete.json, last.
void markComplete(const BatchManifest& m, const BatchJob& job, const JobPaths& p);
// A part of a split job: its outputs, whether it is complete, its marker.
std::vector<std::filesystem::path> partOutputs(const BatchManifest& m, const BatchJob& job, const JobPaths& p, int part);
bool partComplete(const BatchManifest& m, const BatchJob& job, const JobPaths& p, int part);
void markPartComplete(const BatchManifest& m, const BatchJob& job, const JobPaths& p, int part);

}  // namespace phosphor
