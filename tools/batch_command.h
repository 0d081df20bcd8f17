#pragma once
// `phosphor batch MANIFEST --output DIR`: a lighting-study sweep (see
// batch_manifest.h). Every job's scene is checked before anything renders;
// then each job renders into DIR/<job>/ (image.exr, preview.png,
// falsecolor.png, sensors.json/.csv, sensors-<grid>.png) and, last, writes
// DIR/<job>/complete.json. A job with a complete.json whose outputs exist
// is skipped, so an interrupted batch resumes where it stopped and loses
// nothing. The report (DIR/report.csv, DIR/report.html: previews and false
// colour side by side with every job's sensor summaries) is rebuilt from
// the jobs' files, so a resumed batch writes the same report.
//
// Job folder names are the manifest's names made safe file names
// (output_paths.h: a parameter named "../../x" or "/abs" cannot leave
// DIR), and every file a job writes must lie under DIR by its real path:
// a job folder or output that is a symbolic link out of DIR is refused.
//
// "parts": P in the manifest splits every job by sample range into P
// parts (DIR/<job>/part-K/), merged (phosphor merge) when all are done.
// --job K runs job K only and --task T one part of one job (a Slurm array
// task: job T / P, part T % P); neither writes the report;
// --report-only writes the report from finished jobs; --slurm writes
// DIR/batch.sbatch (an array over the jobs, then the report) and, with
// --submit, submits it with sbatch.


#include <optional>
#include <string>

// CLI11 is header-only and costs seconds per file: only the .cpp files that
// declare options include it.
namespace CLI {
class App;
}  // namespace CLI

namespace phosphor {

struct BatchCommandOptions {
  std::string manifest, output;
  std::optional<int> job, task, threads;
  bool reportOnly = false, slurm = false, submit = false, quiet = false;
};

// `phosphor batch` and its options, added to `app`.
CLI::App* addBatchCommand(CLI::App& app, BatchCommandOptions& options);
int runBatch(const BatchCommandOptions& options);

}  // namespace phosphor
