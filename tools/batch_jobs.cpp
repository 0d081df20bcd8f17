#include "batch_jobs.h"

#include <fmt/core.h>

#include <stdexcept>

#include "batch_inputs.h"
#include "core/scene/scene_inputs.h"
#include "output_paths.h"
#include "spectral/atomic_file.h"
#include "spectral/input_files.h"

namespace phosphor {

namespace fs = std::filesystem;

namespace {

// What a marker records of the files the job wrote: their names and
// content hashes, so that a rerun notices an output edited or replaced
// since (a truncated sensors.json is not a finished job).
nlohmann::json outputHashes(const std::vector<fs::path>& files) {
  nlohmann::json out = nlohmann::json::array();
  for (const fs::path& f : files) {
    std::error_code ec;
    if (!fs::is_regular_file(f, ec)) continue;
    out.push_back({{"file", f.filename().string()}, {"fnv1a64", hashHex(hashInputFile(f, "output", kMaxImageBytes))}});
  }
  return out;
}

// A marker counts only if it records the inputs as they are now, and the
// outputs as they are now.
bool markerCurrent(const fs::path& marker, const nlohmann::json& inputs, const std::vector<fs::path>& outputs,
                   const std::string& job, bool quiet) {
  if (!fs::exists(marker)) return false;
  nlohmann::json recorded = readJson(marker);
  std::string change = batchInputsChange(recorded, inputs);
  if (change.empty() && (!recorded.contains("outputHashes") || recorded["outputHashes"] != outputHashes(outputs)))
    change = "its outputs differ from what its complete.json records";
  if (change.empty()) return true;
  if (!quiet) fmt::print(stderr, "phosphor: {}: {}; rendering it again\n", job, change);
  return false;
}

}  // namespace

// Job folder names come from the manifest's parameter names and values:
// made safe file names (output_paths.h: no '/', "..", control character or
// leading '.'), after the job's index, which keeps them unique.
std::vector<BatchJob> jobsOf(const BatchManifest& m) {
  std::vector<BatchJob> jobs = m.jobs();
  for (BatchJob& job : jobs) job.name = safeFileName(job.name);
  return jobs;
}

JobPaths pathsOf(const fs::path& out, const BatchJob& job) {
  fs::path dir = out / job.name;
  return {dir, dir / "scene.json", dir / "image.exr", dir / "preview.png", dir / "falsecolor.png",
          dir / "sensors.json", dir / "complete.json"};
}

bool hasSensors(const BatchJob& job) { return job.scene.contains("sensors"); }

std::vector<fs::path> outputsOf(const BatchManifest& m, const BatchJob& job, const JobPaths& p) {
  std::vector<fs::path> out;
  if (m.renderSpp > 0) out.insert(out.end(), {p.image, p.preview, p.falsecolor});
  if (hasSensors(job)) out.push_back(p.sensors);
  return out;
}

fs::path partDir(const JobPaths& p, int part) { return p.dir / fmt::format("part-{}", part); }

nlohmann::json readJson(const fs::path& path) {
  std::string text = readInputFile(path, "JSON file", kMaxJsonBytes);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": not valid JSON: " + e.what());
  }
}

bool isComplete(const BatchManifest& m, const BatchJob& job, const JobPaths& p, bool quiet) {
  if (!fs::exists(p.complete)) return false;
  std::vector<fs::path> outputs = outputsOf(m, job, p);
  for (const fs::path& f : outputs)
    if (!fs::exists(f)) return false;
  outputs.push_back(p.scene);
  return markerCurrent(p.complete, batchJobInputs(m, job), outputs, job.name, quiet);
}

void markComplete(const BatchManifest& m, const BatchJob& job, const JobPaths& p) {
  nlohmann::json done;
  done["job"] = job.index;
  done["name"] = job.name;
  done["parts"] = m.parts;
  for (std::size_t k = 0; k < m.parameters.size(); ++k) done["parameters"][m.parameters[k].name] = job.valueLabels[k];
  std::vector<fs::path> outputs = outputsOf(m, job, p);
  for (const fs::path& f : outputs) done["outputs"].push_back(f.filename().string());
  done["inputs"] = batchJobInputs(m, job);
  outputs.push_back(p.scene);
  done["outputHashes"] = outputHashes(outputs);
  writeTextAtomically(p.complete, done.dump(2) + "\n");  // last: the job is complete
}

std::vector<fs::path> partOutputs(const BatchManifest& m, const BatchJob& job, const JobPaths& p, int part) {
  std::vector<fs::path> out;
  if (m.renderSpp > 0) out.push_back(partDir(p, part) / "image.exr");
  if (hasSensors(job)) out.push_back(partDir(p, part) / "sensors.json");
  return out;
}

bool partComplete(const BatchManifest& m, const BatchJob& job, const JobPaths& p, int part) {
  return markerCurrent(partDir(p, part) / "complete.json", batchJobInputs(m, job), partOutputs(m, job, p, part),
                       fmt::format("{} part {}", job.name, part), true);
}


void markPartComplete(const BatchManifest& m, const BatchJob& job, const JobPaths& p, int part) {
  nlohmann::json marker = {{"part", part},
                           {"inputs", batchJobInputs(m, job)},
                           {"outputHashes", outputHashes(partOutputs(m, job, p, part))}};
  writeTextAtomically(partDir(p, part) / "complete.json", marker.dump(2) + "\n");
}

}  // namespace phosphor
