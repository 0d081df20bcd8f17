#include "irradiance_report.h"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/output/falsecolor_preview.h"
#include "core/scene/scene_description.h"
#include "spectral/alpha_opic.h"
#include "spectral/atomic_file.h"

namespace phosphor {
namespace {

double valueOf(const IrradianceResults& res, const IrradianceReading& r, int alpha, int group) {
  return alpha < 0 ? res.illuminance(r, group) : res.edi(r, alpha, group);
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (static_cast<unsigned char>(c) < 0x20) {  // a file name may hold any byte
      out += fmt::format("\\u{:04x}", static_cast<unsigned char>(c));
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// "group.<name>.", which starts a group's channel names.
std::string groupName(const std::string& group) { return kLightGroupPrefix + group + "."; }

std::string summaryJson(const GridSummary& g) {
  return fmt::format("{{\"min\": {:.9g}, \"average\": {:.9g}, \"max\": {:.9g}, \"U0\": {:.9g}}}", g.minimum,
                     g.average, g.maximum, g.uniformity);
}

}  // namespace

GridSummary summarizeGrid(const IrradianceResults& res, const IrradianceGrid& grid, int alpha, int group) {
  GridSummary s;
  s.minimum = std::numeric_limits<double>::infinity();
  s.maximum = -s.minimum;
  std::size_t n = std::size_t(grid.rows) * grid.columns;
  for (std::size_t i = grid.first; i < grid.first + n; ++i) {
    double v = valueOf(res, res.readings[i], alpha, group);
    s.minimum = std::min(s.minimum, v);
    s.maximum = std::max(s.maximum, v);
    s.average += v / double(n);
  }
  s.uniformity = s.average > 0.0 ? s.minimum / s.average : 0.0;
  return s;
}

void writeIrradianceCsv(const std::filesystem::path& path, const IrradianceResults& res) {
  std::string text = "sensor,row,column,x,y,z,nx,ny,nz,samples";
  for (std::size_t c = 0; c < res.channels.size(); ++c)
    text += fmt::format(",{0} ({1}),{0} standard error", res.channels[c], res.units[c]);
  for (const char* a : kAlphaOpicChannels) text += fmt::format(",{0} EDI (lx),{0} EDI standard error", a);
  for (const std::string& g : res.groups)
    for (const char* a : kAlphaOpicChannels)
      text += fmt::format(",group.{0}.{1} EDI (lx),group.{0}.{1} EDI standard error", g, a);
  text += "\n";
  for (const IrradianceReading& r : res.readings) {
    text += fmt::format("{},{},{},{:.9g},{:.9g},{:.9g},{:.6g},{:.6g},{:.6g},{}", r.sensor, r.row, r.column,
                        r.position.x, r.position.y, r.position.z, r.normal.x, r.normal.y, r.normal.z, r.samples);
    for (std::size_t c = 0; c < res.channels.size(); ++c)
      text += fmt::format(",{:.9g},{:.9g}", r.mean[c], r.standardError[c]);
    for (int a = 0; a < 5; ++a) text += fmt::format(",{:.9g},{:.9g}", res.edi(r, a), res.ediError(r, a));
    for (int g = 0; g < int(res.groups.size()); ++g)
      for (int a = 0; a < 5; ++a) text += fmt::format(",{:.9g},{:.9g}", res.edi(r, a, g), res.ediError(r, a, g));
    text += "\n";
  }
  writeTextAtomically(path, text);
}

void writeIrradianceJson(const std::filesystem::path& path, const IrradianceResults& res) {
  std::string t = "{\n";
  t += fmt::format("  \"spp\": {},\n  \"batches\": {},\n  \"firstSample\": {},\n  \"seed\": {},\n"
                   "  \"seconds\": {:.3f},\n  \"wavelengths\": {},\n",
                   res.spp, res.batches, res.firstSample, res.seed, res.seconds, jsonString(res.wavelengths));
  if (!res.groups.empty()) {
    t += "  \"groups\": [";
    for (std::size_t g = 0; g < res.groups.size(); ++g) t += fmt::format("{}{}", g ? ", " : "", jsonString(res.groups[g]));
    t += "],\n";
  }
  t += "  \"settings\": {";
  for (std::size_t i = 0; i < res.settings.size(); ++i)
    t += fmt::format("{}{}: {}", i ? ", " : "", jsonString(res.settings[i].first), jsonString(res.settings[i].second));
  t += "},\n";
  t += fmt::format("  \"sceneHash\": {},\n  \"inputs\": [", jsonString(combinedInputHash(res.inputs)));
  for (std::size_t i = 0; i < res.inputs.size(); ++i)
    t += fmt::format("{}\n    {{\"file\": {}, \"fnv1a64\": {}}}", i ? "," : "", jsonString(res.inputs[i].file),
                     jsonString(res.inputs[i].hash));
  t += "\n  ],\n";
  t += "  \"alphaOpicDaylightEfficacy_W_per_lm\": {";
  for (int a = 0; a < 5; ++a)
    t += fmt::format("{}{}: {:.17g}", a ? ", " : "", jsonString(kAlphaOpicChannels[a]), res.daylightEfficacy[a]);
  t += "},\n  \"grids\": [\n";
  for (std::size_t g = 0; g < res.grids.size(); ++g) {
    const IrradianceGrid& grid = res.grids[g];
    std::string groups;
    for (std::size_t k = 0; k < res.groups.size(); ++k)
      groups += fmt::format("{}{}: {{\"illuminance_lx\": {}, \"melanopic_edi_lx\": {}}}", k ? ", " : "",
                            jsonString(res.groups[k]), summaryJson(summarizeGrid(res, grid, -1, int(k))),
                            summaryJson(summarizeGrid(res, grid, 4, int(k))));
    t += fmt::format("    {{\"name\": {}, \"rows\": {}, \"columns\": {}, \"illuminance_lx\": {}, "
                     "\"melanopic_edi_lx\": {}{}}}{}\n",
                     jsonString(grid.name), grid.rows, grid.columns, summaryJson(summarizeGrid(res, grid)),
                     summaryJson(summarizeGrid(res, grid, 4)),
                     groups.empty() ? "" : ", \"groups\": {" + groups + "}", g + 1 < res.grids.size() ? "," : "");
  }
  t += "  ],\n  \"readings\": [\n";
  for (std::size_t i = 0; i < res.readings.size(); ++i) {
    const IrradianceReading& r = res.readings[i];
    t += fmt::format("    {{\"sensor\": {}, \"row\": {}, \"column\": {}, \"position\": [{:.9g}, {:.9g}, {:.9g}], "
                     "\"normal\": [{:.6g}, {:.6g}, {:.6g}], \"samples\": {}, \"values\": {{",
                     jsonString(r.sensor), r.row, r.column, r.position.x, r.position.y, r.position.z, r.normal.x,
                     r.normal.y, r.normal.z, r.samples);
    for (std::size_t c = 0; c < res.channels.size(); ++c) {
      t += fmt::format("{}{}: {{\"mean\": {:.17g}, \"standardError\": {:.17g}, \"units\": {}, \"batchMeans\": [",
                       c ? ", " : "", jsonString(res.channels[c]), r.mean[c], r.standardError[c],
                       jsonString(res.units[c]));
      for (int b = 0; b < res.batches; ++b)
        t += fmt::format("{}{:.17g}", b ? ", " : "", r.batchMeans[c * std::size_t(res.batches) + std::size_t(b)]);
      t += "]}";
    }
    // The EDIs, derived (readIrradianceJson skips "_edi" names): combined, then per group.
    for (int g = -1; g < int(res.groups.size()); ++g)
      for (int a = 0; a < 5; ++a)
        t += fmt::format(", {}: {{\"mean\": {:.9g}, \"standardError\": {:.9g}, \"units\": \"lx\"}}",
                         jsonString((g < 0 ? "" : groupName(res.groups[std::size_t(g)])) + kAlphaOpicChannels[a] + "_edi"),
                         res.edi(r, a, g), res.ediError(r, a, g));
    t += fmt::format("}}}}{}\n", i + 1 < res.readings.size() ? "," : "");
  }
  t += "  ]\n}\n";
  writeTextAtomically(path, t);
}

void writeGridFalseColor(const std::filesystem::path& path, const IrradianceResults& res, const IrradianceGrid& grid,
                         int cell) {
  // Cells big enough for their values, in an image of at most about 1600 px.
  if (cell <= 0) cell = std::clamp(1600 / std::max(grid.rows, grid.columns), 8, 40);
  // Row 0 at the bottom, as a plan view of the grid reads.
  FalseColorGrid shown;
  shown.rows = grid.rows;
  shown.columns = grid.columns;
  shown.cellPixels = cell;
  for (int y = 0; y < grid.rows; ++y)
    for (int column = 0; column < grid.columns; ++column) {
      int row = grid.rows - 1 - y;
      shown.values.push_back(res.readings[grid.first + std::size_t(row) * grid.columns + column].mean[res.photopicChannel]);
    }
  Film film(grid.columns * cell, grid.rows * cell, {"Y"});
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) film.add(x, y, &shown.values[std::size_t(y / cell) * grid.columns + x / cell]);
  FalseColorOptions o;
  o.units = "lx";
  o.grid = shown;
  std::string warning = writeFalseColorPng(path, film, o);
  if (!warning.empty()) fmt::print(stderr, "phosphor: warning: {}: {}\n", path.string(), warning);
}

}  // namespace phosphor
