#pragma once
// What a batch job's outputs depend on, recorded in its complete.json (and
// each part's): the manifest, the base scene, the job's scene as written,
// and every file that scene reads, with content hashes
// (core/scene/scene_inputs.h). A rerun redoes a job whose record differs, so an
// edit to the base scene, a lamp's CSV or the manifest is never skipped as
// complete.

#include <nlohmann/json.hpp>

#include <string>

#include "batch_manifest.h"

namespace phosphor {

// The "inputs" value of a marker: [{"file": ..., "fnv1a64": ...}, ...].
nlohmann::json batchJobInputs(const BatchManifest& m, const BatchJob& job);

// Empty when `marker` records exactly `current`; otherwise why not
// ("/b/office.json differs (...)").
std::string batchInputsChange(const nlohmann::json& marker, const nlohmann::json& current);

}  // namespace phosphor
