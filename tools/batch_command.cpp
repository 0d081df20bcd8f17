#include "batch_command.h"

#include <fmt/core.h>
#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "batch_manifest.h"
#include "core/atomic_file.h"
#include "core/scene_parser.h"
#include "measure_command.h"
#include "render_command.h"

namespace phosphor {
namespace {

namespace fs = std::filesystem;

struct JobPaths {
  fs::path dir, scene, image, preview, falsecolor, sensors, complete;
};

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

bool isComplete(const BatchManifest& m, const BatchJob& job, const JobPaths& p) {
  if (!fs::exists(p.complete)) return false;
  for (const fs::path& f : outputsOf(m, job, p))
    if (!fs::exists(f)) return false;
  return true;
}

// Parses every job's scene before anything renders, so a bad value (a
// missing SPD file, a value of the wrong kind) fails in seconds.
void validateJobs(const BatchManifest& m, const std::vector<BatchJob>& jobs) {
  for (const BatchJob& job : jobs) {
    try {
      parseSceneText(job.scene.dump(2), job.name + "/scene.json", m.baseScene.parent_path());
    } catch (const std::exception& e) {
      std::vector<std::string> values;
      for (std::size_t k = 0; k < m.parameters.size(); ++k)
        values.push_back(m.parameters[k].name + " = " + job.valueLabels[k]);
      throw std::runtime_error(
          fmt::format("{}: job {} ({}): {}", m.file.string(), job.index, fmt::join(values, ", "), e.what()));
    }
  }
}

// Returns the exit code of the render (130 when interrupted).
int runJob(const BatchManifest& m, const BatchJob& job, const fs::path& out, const BatchCommandOptions& o) {
  JobPaths p = pathsOf(out, job);
  fs::create_directories(p.dir);
  writeTextAtomically(p.scene, job.scene.dump(2) + "\n");
  if (m.renderSpp > 0) {
    RenderCommandOptions r;
    r.scene = p.scene.string();
    r.sceneBaseDir = m.baseScene.parent_path().string();
    r.output = p.image.string();
    r.preview = p.preview.string();
    r.falsecolor = p.falsecolor.string();
    r.spp = m.renderSpp;
    if (m.width > 0) r.resolution = {m.width, m.height};
    r.threads = o.threads;
    r.quiet = true;
    int code = runRender(r);
    if (code != 0) return code;
  }
  if (hasSensors(job)) {
    MeasureCommandOptions s;
    s.scene = p.scene.string();
    s.sceneBaseDir = m.baseScene.parent_path().string();
    s.output = p.sensors.string();
    if (m.sensorSpp > 0) s.spp = m.sensorSpp;
    s.threads = o.threads;
    s.quiet = true;
    int code = runMeasure(s);
    if (code != 0) return code;
  }
  nlohmann::json done;
  done["job"] = job.index;
  done["name"] = job.name;
  for (std::size_t k = 0; k < m.parameters.size(); ++k) done["parameters"][m.parameters[k].name] = job.valueLabels[k];
  for (const fs::path& f : outputsOf(m, job, p)) done["outputs"].push_back(f.filename().string());
  writeTextAtomically(p.complete, done.dump(2) + "\n");  // last: the job is complete
  return 0;
}

nlohmann::json readJson(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  try {
    return nlohmann::json::parse(text.str());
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
    if (!isComplete(m, job, p)) {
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
    if (!isComplete(m, job, p)) continue;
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

fs::path writeSlurmScript(const BatchManifest& m, std::size_t jobs, const fs::path& out,
                          const BatchCommandOptions& o) {
  fs::path self = fs::read_symlink("/proc/self/exe");
  std::string cpus = o.threads ? std::to_string(*o.threads) : "2";
  std::string script = fmt::format(
      "#!/bin/bash\n"
      "# Written by phosphor batch --slurm: one array task per job of {}.\n"
      "#SBATCH --job-name=phosphor-batch\n"
      "#SBATCH --array=0-{}\n"
      "#SBATCH --cpus-per-task={}\n"
      "#SBATCH --output={}/slurm-%A_%a.out\n"
      "exec {} batch {} --output {} --job \"$SLURM_ARRAY_TASK_ID\" --threads {} -q\n",
      m.file.string(), jobs - 1, cpus, out.string(), shellQuote(self.string()), shellQuote(m.file.string()),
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
  BatchManifest m = readBatchManifest(o.manifest);
  std::vector<BatchJob> jobs = m.jobs();
  fs::path out = fs::absolute(o.output);
  fs::create_directories(out);
  if (o.job && (*o.job < 0 || *o.job >= int(jobs.size())))
    throw std::runtime_error(fmt::format("--job {} is not a job of {} (0 to {})", *o.job, o.manifest, jobs.size() - 1));

  if (o.reportOnly) {
    writeReport(m, jobs, out);
    if (!o.quiet) fmt::print(stderr, "phosphor: report -> {}\n", (out / "report.html").string());
    return 0;
  }
  validateJobs(m, jobs);
  if (o.slurm) {
    fs::path script = writeSlurmScript(m, jobs.size(), out, o);
    if (!o.submit) {
      fmt::print(stderr, "phosphor: wrote {} ({} array tasks) and report.sbatch; submit with\n"
                 "  id=$(sbatch --parsable {}) && sbatch --dependency=afterok:$id {}\n",
                 script.string(), jobs.size(), script.string(), (out / "report.sbatch").string());
      return 0;
    }
    std::string id = runCommand("sbatch --parsable " + shellQuote(script.string()));
    std::string report = runCommand("sbatch --parsable --dependency=afterok:" + id + " " +
                                    shellQuote((out / "report.sbatch").string()));
    fmt::print("{}\n", id);
    if (!o.quiet) fmt::print(stderr, "phosphor: submitted array job {} and report job {}\n", id, report);
    return 0;
  }

  int ran = 0, skipped = 0;
  for (const BatchJob& job : jobs) {
    if (o.job && job.index != *o.job) continue;
    if (isComplete(m, job, pathsOf(out, job))) {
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
