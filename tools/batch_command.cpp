#include "batch_command.h"

#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "batch_inputs.h"
#include "batch_jobs.h"
#include "batch_manifest.h"
#include "batch_report.h"
#include "batch_slurm.h"
#include "builtin_catalog.h"
#include "core/scene/irradiance_sensors.h"
#include "core/scene/scene_parser.h"
#include "measure_command.h"
#include "merge_command.h"
#include "output_paths.h"
#include "preview_from_exr.h"
#include "render_command.h"
#include "spectral/atomic_file.h"
#include "spectral/input_files.h"

namespace phosphor {
namespace {

namespace fs = std::filesystem;

int sensorSppOf(const BatchManifest& m, const BatchJob& job) {
  if (m.sensorSpp > 0) return m.sensorSpp;
  return job.scene["sensors"].value("spp", IrradianceSensorsDesc{}.spp);
}

// The manifest's lighting states weigh groups that the job's scene has.
void checkLightingStates(const BatchManifest& m, const std::vector<std::string>& groups) {
  for (const LightingState& state : m.lighting) {
    if (groups.size() < 2)
      throw std::runtime_error(fmt::format("lighting state '{}' (line {}) recombines light groups, and the scene "
                                           "has one ({}): give its lights a \"group\"",
                                           state.name, state.line, groups.front()));
    for (const auto& [group, weight] : state.weights)
      if (std::find(groups.begin(), groups.end(), group) == groups.end())
        throw std::runtime_error(fmt::format("lighting state '{}' (line {}): the scene has no light group '{}' "
                                             "(its groups: {})",
                                             state.name, state.line, group, fmt::join(groups, ", ")));
  }
}

// Parses every job's scene before anything renders, so a bad value (a
// missing SPD file, a value of the wrong kind) fails in seconds.
void validateJobs(const BatchManifest& m, const std::vector<BatchJob>& jobs) {
  for (const BatchJob& job : jobs) {
    try {
      SceneDescription desc =
          parseSceneText(job.scene.dump(2), job.name + "/scene.json", m.baseScene.parent_path(), builtinCatalog());
      checkLightingStates(m, lightGroupNames(desc));
      // Every part needs a sample (a part of none would be an empty render),
      // and a sensor part whole batches (irradiance_measurement.h).
      if (hasSensors(job)) {
        const int spp = sensorSppOf(m, job);
        checkSensorBatches(spp, kDefaultSensorBatches);
        if (spp / kDefaultSensorBatches < m.parts)
          throw std::runtime_error(fmt::format("\"parts\": {} is more than its {} sensor samples make in rounds of "
                                               "{} (one sample per batch)", m.parts, spp, kDefaultSensorBatches));
      }
    } catch (const std::exception& e) {
      std::vector<std::string> values;
      for (std::size_t k = 0; k < m.parameters.size(); ++k)
        values.push_back(m.parameters[k].name + " = " + job.valueLabels[k]);
      throw std::runtime_error(
          fmt::format("{}: job {} ({}): {}", m.file.string(), job.index, fmt::join(values, ", "), e.what()));
    }
  }
}

// The samples of part `part` of `parts` of a budget of `spp`.
std::pair<int, int> partRange(int spp, int part, int parts) {
  int first = int(std::int64_t(spp) * part / parts), next = int(std::int64_t(spp) * (part + 1) / parts);
  return {first, next - first};
}


// A job's folders must stay under --output, real paths compared: a folder
// that is a symbolic link to elsewhere is refused, not written through.
void checkUnder(const fs::path& dir, const fs::path& out) {
  if (!liesUnder(dir, out))
    throw std::runtime_error(dir.string() + " leads outside the output folder " + out.string() +
                             " (a symbolic link?); remove it or choose another --output");
}

// Before the job writes anything: its folder, and every symbolic link
// already inside it (an output named through a link would be written
// where the link points), must stay under --output.
void checkJobFolder(const JobPaths& p, const fs::path& out) {
  checkUnder(p.dir, out);
  std::error_code ec;
  // Nor a link to another job's folder, which would write both jobs' files
  // into one place.
  if (fs::is_symlink(p.dir, ec))
    throw std::runtime_error(p.dir.string() + " is a symbolic link; a job's folder must be its own (remove the link)");
  if (!fs::is_directory(p.dir, ec)) return;
  for (auto it = fs::recursive_directory_iterator(p.dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (it->is_symlink(ec) && !liesUnder(it->path(), p.dir))
      throw std::runtime_error(it->path().string() + " leads outside its job's folder " + p.dir.string() +
                               " (a symbolic link); remove it");
}

void writeJobScene(const BatchJob& job, const JobPaths& p, const fs::path& out) {
  checkJobFolder(p, out);
  fs::create_directories(p.dir);
  writeTextAtomically(p.scene, job.scene.dump(2) + "\n");
}

// Renders the image and measures the sensors of samples [first, first +
// count) into `dir` (image.exr, sensors.json; previews only for a whole
// job). Returns the exit code (130 when interrupted).
int renderSamples(const BatchManifest& m, const BatchJob& job, const JobPaths& p, const fs::path& dir, int part,
                  const fs::path& out, const BatchCommandOptions& o) {
  checkUnder(dir, out);
  fs::create_directories(dir);
  bool whole = m.parts == 1;
  if (m.renderSpp > 0) {
    auto [first, count] = partRange(m.renderSpp, part, m.parts);
    RenderCommandOptions r;
    r.scene = p.scene.string();
    r.sceneBaseDir = m.baseScene.parent_path().string();
    r.output = (dir / "image.exr").string();
    r.outputRoot = out.string();
    if (whole) {
      r.preview = p.preview.string();
      r.falsecolor = p.falsecolor.string();
    }
    r.samples.spp = count;
    r.samples.firstSample = std::uint32_t(first);
    if (m.width > 0) r.resolution = {m.width, m.height};
    r.samples.threads = o.threads;
    r.quiet = true;
    int code = runRender(r);
    if (code != 0) return code;
  }
  if (hasSensors(job)) {
    // In whole rounds of one sample per batch, so every part has each batch equally.
    auto [firstRound, rounds] = partRange(sensorSppOf(m, job) / kDefaultSensorBatches, part, m.parts);
    const int first = firstRound * kDefaultSensorBatches, count = rounds * kDefaultSensorBatches;
    MeasureCommandOptions s;
    s.scene = p.scene.string();
    s.sceneBaseDir = m.baseScene.parent_path().string();
    s.output = (dir / "sensors.json").string();
    s.outputRoot = out.string();
    s.samples.spp = count;
    s.samples.firstSample = std::uint32_t(first);
    s.samples.threads = o.threads;
    s.quiet = true;
    int code = runMeasure(s);
    if (code != 0) return code;
  }
  return 0;
}

// Merges a split job's parts into its outputs once every part is done
// (phosphor merge, then the previews from the merged image). Returns false
// while parts are missing.
bool finishSplitJob(const BatchManifest& m, const BatchJob& job, const JobPaths& p, const fs::path& out) {
  for (int k = 0; k < m.parts; ++k)
    if (!partComplete(m, job, p, k)) return false;
  auto parts = [&](const char* file) {
    std::vector<std::string> v;
    for (int k = 0; k < m.parts; ++k) v.push_back((partDir(p, k) / file).string());
    return v;
  };
  if (m.renderSpp > 0) {
    runMerge(parts("image.exr"), p.image.string(), true, out.string());
    SceneDescription desc = parseSceneFile(p.scene, m.baseScene.parent_path(), builtinCatalog());
    writePreviewsFromExr(p.image, p.preview, p.falsecolor, desc.camera.exposure);
  }
  if (hasSensors(job)) runMerge(parts("sensors.json"), p.sensors.string(), true, out.string());
  markComplete(m, job, p);
  return true;
}

// Runs one job (every part, or only `onlyPart`), skipping finished parts.
int runJob(const BatchManifest& m, const BatchJob& job, const fs::path& out, const BatchCommandOptions& o,
           std::optional<int> onlyPart = std::nullopt) {
  JobPaths p = pathsOf(out, job);
  writeJobScene(job, p, out);
  if (m.parts == 1) {
    int code = renderSamples(m, job, p, p.dir, 0, out, o);
    if (code != 0) return code;
    markComplete(m, job, p);
    return 0;
  }
  for (int k = 0; k < m.parts; ++k) {
    if ((onlyPart && k != *onlyPart) || partComplete(m, job, p, k)) continue;
    int code = renderSamples(m, job, p, partDir(p, k), k, out, o);
    if (code != 0) return code;
    markPartComplete(m, job, p, k);
  }
  if (!onlyPart) finishSplitJob(m, job, p, out);
  return 0;
}

// The files the batch writes (its reports, and every job's files) replace
// no input: not the manifest, the base scene or a file a parameter names.
// Only files whose folder exists can be an existing input.
void checkBatchOutputs(const BatchManifest& m, const std::vector<BatchJob>& jobs, const fs::path& out) {
  OutputFiles files;
  std::error_code ec;
  auto add = [&](const std::string& what, const fs::path& f) {
    if (fs::is_directory(f.parent_path(), ec)) files.add(what, f);
  };
  for (const char* name : {"report.csv", "report.html", "batch.sbatch", "report.sbatch"})
    add(std::string("--output's ") + name, out / name);
  for (const BatchJob& job : jobs) {
    JobPaths p = pathsOf(out, job);
    checkJobFolder(p, out);
    for (const fs::path& f : {p.scene, p.image, p.preview, p.falsecolor, p.sensors, p.complete})
      add("job " + job.name + "'s " + f.filename().string(), f);
    add("job " + job.name + "'s sensors.csv", p.dir / "sensors.csv");
    for (int k = 0; m.parts > 1 && k < m.parts; ++k)
      for (const char* name : {"image.exr", "sensors.json", "sensors.csv", "complete.json"})
        add(fmt::format("job {} part {}'s {}", job.name, k, name), partDir(p, k) / name);
  }
  files.protect("the manifest", m.file);
  files.protect("the base scene", m.baseScene);
  for (const BatchParameter& p : m.parameters)
    for (const nlohmann::json& v : p.values)
      if (v.is_string()) files.protect("a file of parameter '" + p.name + "'", v.get<std::string>());
  if (fs::is_directory(out)) files.check();
}

}  // namespace

CLI::App* addBatchCommand(CLI::App& app, BatchCommandOptions& o) {
  CLI::App* c = app.add_subcommand("batch", "Run a sweep of jobs from a manifest (images, sensors, report)");
  c->add_option("manifest", o.manifest, "Batch manifest (JSON)")->required();
  c->add_option("--output", o.output, "Output folder")->required();
  c->add_option("--job", o.job, "Run only this job");
  c->add_option("--task", o.task, "Run only this part of a job (a Slurm array index)");
  c->add_option("--threads", o.threads, "Worker threads per job (default: all cores)");
  c->add_flag("--report-only", o.reportOnly, "Only rebuild the report from finished jobs");
  c->add_flag("--slurm", o.slurm, "Write a Slurm array script instead of running");
  c->add_flag("--submit", o.submit, "With --slurm: submit it with sbatch");
  c->add_flag("-q,--quiet", o.quiet, "No progress lines");
  return c;
}

int runBatch(const BatchCommandOptions& o) {
  if (o.output.empty()) throw std::runtime_error("no output folder (--output DIR)");
  fs::path out = fs::absolute(o.output);
  if (fs::exists(out) && !fs::is_directory(out))
    throw std::runtime_error("--output " + o.output + " is a file, not a folder");
  if (o.job && o.task) throw std::runtime_error("--job and --task: give one (a task names its job and part)");
  if (o.submit && !o.slurm) throw std::runtime_error("--submit submits the Slurm script: give --slurm too");
  BatchManifest m = readBatchManifest(o.manifest);
  std::vector<BatchJob> jobs = jobsOf(m);
  if (o.job && (*o.job < 0 || *o.job >= int(jobs.size())))
    throw std::runtime_error(fmt::format("--job {} is not a job of {} (0 to {})", *o.job, o.manifest, jobs.size() - 1));
  const int tasks = int(jobs.size()) * m.parts;
  if (o.task && (*o.task < 0 || *o.task >= tasks))
    throw std::runtime_error(fmt::format("--task {} is not a task of {} (0 to {})", *o.task, o.manifest, tasks - 1));
  checkBatchOutputs(m, jobs, out);  // before anything is written
  if (!o.reportOnly) validateJobs(m, jobs);
  fs::create_directories(out);

  if (o.reportOnly) {
    // Split jobs whose parts all finished (array tasks) are merged here.
    if (m.parts > 1)
      for (const BatchJob& job : jobs)
        if (!isComplete(m, job, pathsOf(out, job), true)) finishSplitJob(m, job, pathsOf(out, job), out);
    writeReport(m, jobs, out);
    if (!o.quiet) fmt::print(stderr, "phosphor: report -> {}\n", (out / "report.html").string());
    return 0;
  }
  if (o.slurm) {
    fs::path script = writeSlurmScript(m, std::size_t(tasks), out, o.threads);
    if (!o.submit) {
      fmt::print(stderr, "phosphor: wrote {} ({} array tasks) and report.sbatch; submit with\n"
                 "  id=$(sbatch --parsable {}) && sbatch --dependency=afterok:$id {}\n",
                 script.string(), tasks, script.string(), (out / "report.sbatch").string());
      return 0;
    }
    auto [id, report] = submitSlurmScripts(out);
    fmt::print("{}\n", id);
    if (!o.quiet) fmt::print(stderr, "phosphor: submitted array job {} and report job {}\n", id, report);
    return 0;
  }

  if (o.task) {  // one Slurm array task: one part of one job
    const BatchJob& job = jobs[std::size_t(*o.task / m.parts)];
    int part = *o.task % m.parts;
    if (!o.quiet) fmt::print(stderr, "phosphor: task {}: job {}, part {} of {}\n", *o.task, job.name, part + 1, m.parts);
    return runJob(m, job, out, o, m.parts > 1 ? std::optional<int>(part) : std::nullopt);
  }
  int ran = 0, skipped = 0;
  for (const BatchJob& job : jobs) {
    if (o.job && job.index != *o.job) continue;
    if (isComplete(m, job, pathsOf(out, job), o.quiet)) {
      ++skipped;
      if (!o.quiet) fmt::print(stderr, "phosphor: job {}/{} {}: complete, skipped\n", job.index + 1, jobs.size(), job.name);
      continue;
    }
    if (!o.quiet) fmt::print(stderr, "phosphor: job {}/{} {}...\n", job.index + 1, jobs.size(), job.name);
    int code = runJob(m, job, out, o);
    if (code != 0) {
      fmt::print(stderr, "phosphor: batch stopped at job {} ({}); run it again to resume\n", job.name,
                 code == 130 ? "interrupted" : "failed");
      return code;
    }
    ++ran;
  }
  if (!o.job) writeReport(m, jobs, out);
  if (!o.quiet)
    fmt::print(stderr, "phosphor: {} jobs rendered, {} already complete -> {}\n", ran, skipped,
               o.job ? (out / jobs[std::size_t(*o.job)].name).string() : (out / "report.html").string());
  return 0;
}

}  // namespace phosphor
