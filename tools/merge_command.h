#pragma once
// `phosphor merge PART... -o OUT`: combines the parts of a render or of a
// sensor measurement split by sample range (--first-sample, the same seed
// and settings). EXR parts: every channel is the sample-count weighted mean
// of the parts' (all channels are means of per-sample estimates, so this is
// the image of the whole range up to float rounding). JSON sensor parts:
// means and standard errors pooled exactly (irradiance_merge.h), written
// with the CSV and grid images like `phosphor measure`. Parts with
// overlapping sample ranges, different settings, or an interrupted render
// (pixels with n or n + 1 samples) are errors naming the part.


#include <string>
#include <vector>

// CLI11 is header-only and costs seconds per file: only the .cpp files that
// declare options include it.
namespace CLI {
class App;
}  // namespace CLI

namespace phosphor {

struct MergeCommandOptions {
  std::vector<std::string> parts;
  std::string output;
  bool quiet = false;
};

// `phosphor merge` and its options, added to `app`.
CLI::App* addMergeCommand(CLI::App& app, MergeCommandOptions& options);

// -o is checked before any part is read (output_paths.h): never one of the
// parts; with `outputRoot`, it must lie under that folder (batch jobs).
int runMerge(const std::vector<std::string>& parts, const std::string& output, bool quiet,
             const std::string& outputRoot = "");

}  // namespace phosphor
