#include "batch_command.h"

#include <fmt/core.h>
#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "batch_inputs.h"
#include "batch_manifest.h"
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

struct JobPaths {
  fs::path dir, scene, image, preview, falsecolor, sensors, complete;
};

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

nlohmann::json readJson(const fs::path& path);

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

bool isComplete(const BatchManifest& m, const BatchJob& job, const JobPaths& p, bool quiet) {
  if (!fs::exists(p.complete)) return false;
  std::vector<fs::path> outputs = outputsOf(m, job, p);
  for (const fs::path& f : outputs)
    if (!fs::exists(f)) return false;
  outputs.push_back(p.scene);
  return markerCurrent(p.complete, batchJobInputs(m, job), outputs, job.name, quiet);
}

int sensorSppOf(const BatchManifest& m, const BatchJob& job) {
  if (m.sensorSpp > 0) return m.sensorSpp;
  return job.scene["sensors"].value("spp", IrradianceSensorsDesc{}.spp);
}

// Parses every job's scene before anything renders, so a bad value (a
// missing SPD file, a value of the wrong kind) fails in seconds.
void validateJobs(const BatchManifest& m, const std::vector<BatchJob>& jobs) {
  for (const BatchJob& job : jobs) {
    try {
      parseSceneText(job.scene.dump(2), job.name + "/scene.json", m.baseScene.parent_path(), builtinCatalog());
      // Every part needs a sample (a part of none would be an empty render).
      if (hasSensors(job) && sensorSppOf(m, job) < m.parts)
        throw std::runtime_error(fmt::format("\"parts\": {} is more than its {} sensor samples", m.parts,
                                             sensorSppOf(m, job)));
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


fs::path partDir(const JobPaths& p, int part) { return p.dir / fmt::format("part-{}", part); }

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
    auto [first, count] = partRange(sensorSppOf(m, job), part, m.parts);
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
    nlohmann::json marker = {{"part", k},
                              {"inputs", batchJobInputs(m, job)},
                              {"outputHashes", outputHashes(partOutputs(m, job, p, k))}};
    writeTextAtomically(partDir(p, k) / "complete.json", marker.dump(2) + "\n");
  }
  if (!onlyPart) finishSplitJob(m, job, p, out);
  return 0;
}

nlohmann::json readJson(const fs::path& path) {
  std::string text = readInputFile(path, "JSON file", kMaxJsonBytes);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": not valid JSON: " + e.what());
  }
}

std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

// One row per job: its parameters, then per grid the illuminance summary
// and the average melanopic EDI, and per point its illuminance and
// melanopic EDI, read back from the job's sensors.json.
void writeReport(const BatchManifest& m, const std::vector<BatchJob>& jobs, const fs::path& out) {
  std::vector<std::string> header = {"job"};
  for (const BatchParameter& p : m.parameters) header.push_back(p.name);
  std::vector<std::vector<std::string>> rows;
  bool headerDone = false;
  int missing = 0;
  for (const BatchJob& job : jobs) {
    JobPaths p = pathsOf(out, job);
    if (!isComplete(m, job, p, true)) {
      ++missing;
      continue;
    }
    std::vector<std::string> row = {job.name};
    row.insert(row.end(), job.valueLabels.begin(), job.valueLabels.end());
    if (hasSensors(job)) {
      nlohmann::json s = readJson(p.sensors);
      for (const auto& g : s["grids"]) {
        std::string n = g["name"];
        const auto& e = g["illuminance_lx"];
        for (const char* k : {"min", "average", "max", "U0"}) row.push_back(fmt::format("{:.6g}", e[k].get<double>()));
        row.push_back(fmt::format("{:.6g}", g["melanopic_edi_lx"]["average"].get<double>()));
        if (!headerDone)
          for (const char* k : {"E min (lx)", "E avg (lx)", "E max (lx)", "U0", "mEDI avg (lx)"})
            header.push_back(n + " " + k);
      }
      for (const auto& r : s["readings"]) {
        std::string n = r["sensor"];
        bool inGrid = false;
        for (const auto& g : s["grids"]) inGrid = inGrid || g["name"] == n;
        if (inGrid) continue;
        row.push_back(fmt::format("{:.6g}", r["values"]["illuminance"]["mean"].get<double>()));
        row.push_back(fmt::format("{:.6g}", r["values"]["melanopic_edi"]["mean"].get<double>()));
        if (!headerDone) {
          header.push_back(n + " E (lx)");
          header.push_back(n + " mEDI (lx)");
        }
      }
    }
    headerDone = true;
    rows.push_back(row);
  }

  std::string csv = fmt::format("{}\n", fmt::join(header, ","));
  for (const auto& r : rows) csv += fmt::format("{}\n", fmt::join(r, ","));
  writeTextAtomically(out / "report.csv", csv);

  std::string html = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Phosphor batch</title>\n"
                     "<style>body{font-family:sans-serif} td,th{padding:4px 8px;text-align:right}"
                     " img{max-width:320px}</style></head><body>\n";
  html += fmt::format("<h1>{}</h1>\n<p>Base scene {}; {} jobs{}.</p>\n<table border=\"1\" cellspacing=\"0\">\n<tr>",
                      htmlEscape(m.file.filename().string()), htmlEscape(m.baseScene.string()), jobs.size(),
                      missing ? fmt::format(", {} not finished", missing) : "");
  for (const std::string& h : header) html += "<th>" + htmlEscape(h) + "</th>";
  html += "</tr>\n";
  for (const auto& r : rows) {
    html += "<tr>";
    for (const std::string& c : r) html += "<td>" + htmlEscape(c) + "</td>";
    html += "</tr>\n";
  }
  html += "</table>\n";
  for (const BatchJob& job : jobs) {
    JobPaths p = pathsOf(out, job);
    if (!isComplete(m, job, p, true)) continue;
    html += fmt::format("<h2>{}</h2>\n<p>", htmlEscape(job.name));
    std::vector<std::string> images;
    if (m.renderSpp > 0) images = {"preview.png", "falsecolor.png"};
    for (const auto& entry : fs::directory_iterator(p.dir)) {
      std::string f = entry.path().filename().string();
      if (f.rfind("sensors-", 0) == 0 && entry.path().extension() == ".png") images.push_back(f);
    }
    std::sort(images.begin() + (m.renderSpp > 0 ? 2 : 0), images.end());
    for (const std::string& f : images) html += fmt::format("<img src=\"{}/{}\" alt=\"{}\"> ", job.name, f, f);
    html += "</p>\n";
  }
  html += "</body></html>\n";
  writeTextAtomically(out / "report.html", html);
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

fs::path writeSlurmScript(const BatchManifest& m, std::size_t tasks, const fs::path& out,
                          const BatchCommandOptions& o) {
  fs::path self = fs::read_symlink("/proc/self/exe");
  std::string cpus = o.threads ? std::to_string(*o.threads) : "2";
  std::string script = fmt::format(
      "#!/bin/bash\n"
      "# Written by phosphor batch --slurm: one array task per job (and part) of {}.\n"
      "#SBATCH --job-name=phosphor-batch\n"
      "#SBATCH --array=0-{}\n"
      "#SBATCH --cpus-per-task={}\n"
      "#SBATCH --output={}/slurm-%A_%a.out\n"
      "exec {} batch {} --output {} --task \"$SLURM_ARRAY_TASK_ID\" --threads {} -q\n",
      m.file.string(), tasks - 1, cpus, out.string(), shellQuote(self.string()), shellQuote(m.file.string()),
      shellQuote(out.string()), cpus);
  fs::path path = out / "batch.sbatch";
  writeTextAtomically(path, script);
  fs::permissions(path, fs::perms::owner_exec, fs::perm_options::add);
  std::string report = fmt::format(
      "#!/bin/bash\n#SBATCH --job-name=phosphor-report\n#SBATCH --output={}/slurm-report-%j.out\n"
      "exec {} batch {} --output {} --report-only\n",
      out.string(), shellQuote(self.string()), shellQuote(m.file.string()), shellQuote(out.string()));
  writeTextAtomically(out / "report.sbatch", report);
  return path;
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

std::string runCommand(const std::string& command) {
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run: " + command);
  std::string output;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe)) output += buf;
  if (::pclose(pipe) != 0) throw std::runtime_error("'" + command + "' failed: " + output);
  while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
  return output;
}

}  // namespace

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
    fs::path script = writeSlurmScript(m, std::size_t(tasks), out, o);
    if (!o.submit) {
      fmt::print(stderr, "phosphor: wrote {} ({} array tasks) and report.sbatch; submit with\n"
                 "  id=$(sbatch --parsable {}) && sbatch --dependency=afterok:$id {}\n",
                 script.string(), tasks, script.string(), (out / "report.sbatch").string());
      return 0;
    }
    std::string id = runCommand("sbatch --parsable " + shellQuote(script.string()));
    std::string report = runCommand("sbatch --parsable --dependency=afterok:" + id + " " +
                                    shellQuote((out / "report.sbatch").string()));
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
