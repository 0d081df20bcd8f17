#include "batch_report.h"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <string>

#include "batch_jobs.h"
#include "spectral/atomic_file.h"

namespace phosphor {

namespace fs = std::filesystem;

namespace {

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

}  // namespace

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

}  // namespace phosphor
