#include "measure_command.h"

#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <oneapi/tbb/global_control.h>

#include <filesystem>
#include <memory>
#include <stdexcept>

#include "core/render/scene.h"
#include "core/render/sample_range.h"
#include "core/scene/scene_inputs.h"
#include "core/scene/scene_parser.h"
#include "core/scene/setting_ranges.h"
#include "builtin_catalog.h"
#include "command_limits.h"
#include "integrators/job/render_job.h"
#include "integrators/irradiance/irradiance_report.h"
#include "output_paths.h"

namespace phosphor {

namespace {

std::filesystem::path reportStem(const std::string& output) {
  std::filesystem::path stem = output;
  return stem.replace_extension();
}

std::filesystem::path gridImage(const std::string& output, const std::string& grid) {
  return reportStem(output).string() + "-" + safeFileName(grid) + ".png";
}

}  // namespace

void addIrradianceReports(OutputFiles& files, const std::string& output, const std::vector<std::string>& grids) {
  files.add("-o", output);
  files.add("-o's CSV", reportStem(output).string() + ".csv");
  for (const std::string& g : grids) files.add("-o's image of grid '" + g + "'", gridImage(output, g));
}

void writeIrradianceReports(const OutputFiles& files, const std::string& output, const IrradianceResults& res,
                            bool quiet) {
  writeIrradianceJson(files.stagingPath(output), res);
  writeIrradianceCsv(files.stagingPath(reportStem(output).string() + ".csv"), res);
  for (const IrradianceGrid& g : res.grids)
    writeGridFalseColor(files.stagingPath(gridImage(output, g.name)), res, g);
  if (quiet) return;
  // The combined light, then each light group's share (group < 0: combined).
  for (int group = -1; group < int(res.groups.size()); ++group) {
    const std::string of = group < 0 ? "" : " of light group '" + res.groups[std::size_t(group)] + "'";
    for (const IrradianceGrid& g : res.grids) {
      GridSummary e = summarizeGrid(res, g, -1, group), m = summarizeGrid(res, g, 4, group);
      fmt::print(stderr, "phosphor: grid '{}' ({}x{}){}: illuminance min {:.4g} avg {:.4g} max {:.4g} lx, U0 {:.3f}; "
                 "melanopic EDI avg {:.4g} lx\n", g.name, g.columns, g.rows, of, e.minimum, e.average, e.maximum,
                 e.uniformity, m.average);
    }
    const std::size_t photopic = res.channelOf(std::size_t(res.photopicChannel), group);
    for (const IrradianceReading& r : res.readings)
      if (r.row == 0 && r.column == 0 && std::none_of(res.grids.begin(), res.grids.end(),
                                                      [&](const IrradianceGrid& g) { return g.name == r.sensor; }))
        fmt::print(stderr, "phosphor: point '{}'{}: {:.4g} ± {:.2g} lx, melanopic EDI {:.4g} ± {:.2g} lx\n", r.sensor,
                   of, r.mean[photopic], r.standardError[photopic], res.edi(r, 4, group), res.ediError(r, 4, group));
  }
}

CLI::App* addMeasureCommand(CLI::App& app, MeasureCommandOptions& o) {
  CLI::App* c = app.add_subcommand("measure", "Measure the scene's irradiance sensors (lighting studies)");
  c->add_option("scene", o.scene, "Scene file with a \"sensors\" block")->required();
  c->add_option("-o,--output", o.output, "Results JSON (the CSV and grid PNGs go beside it)")->required();
  addSampleFlags(*c, o.samples, "Samples per sensor point (default: the scene's sensors.spp)");
  c->add_option("--batches", o.batches,
                "Independent randomisations the standard errors come from (default 16, at least 2); the samples "
                "per point (and each --first-sample part's) must be a multiple of it, or measure refuses");
  addRenderSettingsFlags(*c, o.settings, SettingsFlagsFor::kSensors);
  c->add_flag("-q,--quiet", o.quiet, "No summary lines");
  return c;
}

void checkMeasureFlags(const MeasureCommandOptions& o) {
  if (o.output.empty() || std::filesystem::path(o.output).extension() != ".json")
    throw std::runtime_error("-o must name a .json file (the CSV and grid images go beside it)");
  checkSampleFlags(o.samples);
  checkRenderSettingsFlags(o.settings);
  if (o.batches < 2) throw std::runtime_error(fmt::format("--batches must be at least 2, found {}", o.batches));
  if (o.samples.spp) {
    try {
      checkSensorBatches(*o.samples.spp, o.batches);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(fmt::format("--spp {}: {}", *o.samples.spp, e.what()));
    }
  }
}

int runMeasure(const MeasureCommandOptions& o) {
  checkMeasureFlags(o);
  // Fail before measuring, not after, when a report could not be written
  // (the grids' images are checked once the scene names them).
  OutputFiles files;
  files.add("-o", o.output);
  files.protect("the scene", o.scene);
  if (!o.outputRoot.empty()) files.confineTo(o.outputRoot);
  files.check();
  const SpectrumCatalog& catalog = builtinCatalog();
  SceneDescription desc = o.sceneBaseDir.empty() ? parseSceneFile(o.scene, catalog)
                                                 : parseSceneFile(o.scene, o.sceneBaseDir, catalog);
  if (desc.sensors.empty()) throw std::runtime_error(o.scene + ": the scene has no \"sensors\" block");
  const std::uint32_t firstSample = o.samples.firstSample.value_or(0);
  requireSampleRange(firstSample, std::uint64_t(o.samples.spp.value_or(desc.sensors.spp)), "--first-sample with --spp");
  try {
    checkSensorBatches(o.samples.spp.value_or(desc.sensors.spp), o.batches);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(o.scene + ": sensors.spp: " + e.what() + ", or --spp");
  }
  OutputFiles reports;
  std::vector<std::string> grids;
  for (const IrradianceGridDesc& g : desc.sensors.grids) grids.push_back(g.name);
  addIrradianceReports(reports, o.output, grids);
  protectSceneFiles(reports, o.scene, desc.inputFiles);
  if (!o.outputRoot.empty()) reports.confineTo(o.outputRoot);
  reports.check();
  Scene scene(desc, catalog);
  std::unique_ptr<tbb::global_control> limit;
  if (o.samples.threads)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, *o.samples.threads);
  IrradianceResults res =
      measureSensors(scene, desc, catalog, withFlags(desc.render, o.settings), o.samples.spp.value_or(0), firstSample,
                     o.batches);
  res.inputs = hashSceneInputs(desc);
  writeIrradianceReports(reports, o.output, res, o.quiet);
  reports.commit();  // all or nothing: an earlier OUT.json stays until every report is written
  fmt::print(stderr, "phosphor: {} sensor points, {} spp in {} batches in {:.2f} s -> {}\n", res.readings.size(),
             res.spp, res.batches, res.seconds, o.output);
  return 0;
}

}  // namespace phosphor
