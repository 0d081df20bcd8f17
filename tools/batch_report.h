#pragma once
// The batch's report, rebuilt from the finished jobs' files: report.csv
// (a row per job and lighting state: its parameters, the state, each
// grid's illuminance summary and average melanopic EDI, each point's
// illuminance and melanopic EDI; the states are "all on", with two or more
// light groups each group alone, and the manifest's "lighting") and
// report.html (the same table, then each job's previews and sensor images).

#include <filesystem>
#include <vector>

#include "batch_manifest.h"

namespace phosphor {

void writeReport(const BatchManifest& m, const std::vector<BatchJob>& jobs, const std::filesystem::path& out);

}  // namespace phosphor
