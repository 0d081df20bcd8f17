#include "merge_command.h"

#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "core/output/exr_file.h"
#include "core/output/image_metadata.h"
#include "core/render/sample_range.h"
#include "core/scene/scene_inputs.h"
#include "input_image.h"
#include "integrators/irradiance/irradiance_merge.h"
#include "measure_command.h"
#include "output_paths.h"
#include "relight_command.h"

namespace phosphor {
namespace {

namespace fs = std::filesystem;

struct ExrPart {
  std::string path;
  ExrHeader header;
  std::vector<float> pixels;
  std::uint64_t spp = 0, first = 0;
};

std::string attribute(const ExrHeader& header, const char* name) { return header.text(name); }

std::uint64_t number(const ExrPart& p, const char* name) { return headerCount(p.header, p.path, name); }

ExrPart readPart(const std::string& path) {
  ExrPixels image = readInputImage(path);
  ExrPart p;
  p.path = path;
  p.header = std::move(image.header);
  p.pixels = std::move(image.pixels);
  if (attribute(p.header, "phosphor:interrupted") == "yes" || number(p, "phosphor:sppMin") != number(p, "phosphor:sppMax"))
    throw std::runtime_error(path + ": an interrupted render (pixels have n or n + 1 samples); render the part again");
  if (!attribute(p.header, kRelightWeightsAttribute).empty())
    throw std::runtime_error(path + ": a relit image (phosphor relight changed its pixels); merge the renders, then relight");
  p.spp = number(p, "phosphor:spp");
  p.first = number(p, "phosphor:firstSample");
  requireSampleRange(p.first, p.spp, path);
  return p;
}

// The files the parts were rendered from (their recorded inputs) are inputs
// of the merge too: its outputs must not replace one (a sensor merge to
// lamp.json writes lamp.csv beside it).
void protectRecordedInputs(OutputFiles& files, const InputHashes& inputs) {
  for (const InputHash& i : inputs) files.protect("a file the parts were rendered from", i.file);
  files.check();
}

void mergeImages(const std::vector<std::string>& paths, const std::string& output, OutputFiles& files, bool quiet) {
  std::vector<ExrPart> parts;
  for (const std::string& p : paths) parts.push_back(readPart(p));
  const ExrPart& a = parts[0];
  for (const ExrPart& p : parts) {
    // The same pixels of the same image: a crop is the data window.
    const ImageWindows pw = imageWindows(p.header), aw = imageWindows(a.header);
    if (pw != aw)
      throw std::runtime_error(fmt::format("{}: cannot merge: it holds {} and {} {}", p.path, describeWindows(pw),
                                           a.path, describeWindows(aw)));
    if (p.header.width != a.header.width || p.header.height != a.header.height || p.header.channels != a.header.channels)
      throw std::runtime_error(p.path + ": its size or channels differ from " + a.path + "'s");
    // Parts of one render read the same scene and files, byte for byte.
    std::string change = describeInputChange(attribute(p.header, kInputsAttribute), attribute(a.header, kInputsAttribute),
                                             "in " + p.path, "in " + a.path);
    if (change.empty() && attribute(a.header, kInputsAttribute).empty())
      change = "no content hashes of the inputs are recorded (an older Phosphor?)";
    if (!change.empty()) throw std::runtime_error(p.path + ": cannot merge: " + change);
    // Every setting that changes the estimate, and what the channels mean
    // (R, G, B in another colour space must not be averaged).
    for (const char* key : {"phosphor:scene", "phosphor:seed", "phosphor:integrator", "phosphor:wavelengths",
                            "phosphor:cmisEpsilon", "phosphor:maxDepth", "phosphor:branches", "phosphor:dispersion", "phosphor:technique",
                            "phosphor:reuseBlock", "phosphor:sensor", "phosphor:lightGroups", "phosphor:units", "phosphor:colorspace",
                            "phosphor:ocioConfig"})
      if (attribute(p.header, key) != attribute(a.header, key))
        throw std::runtime_error(fmt::format("{}: {} is '{}' but {} has '{}'", p.path, key, attribute(p.header, key),
                                             a.path, attribute(a.header, key)));
  }
  protectRecordedInputs(files, decodeInputHashes(attribute(a.header, kInputsAttribute)));
  std::vector<std::size_t> order(parts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return parts[x].first < parts[y].first; });
  for (std::size_t k = 1; k < order.size(); ++k) {
    const ExrPart &prev = parts[order[k - 1]], &next = parts[order[k]];
    if (next.first < prev.first + prev.spp)
      throw std::runtime_error(fmt::format("{} and {} overlap: samples {}–{} and {}–{}", prev.path, next.path,
                                           prev.first, prev.first + prev.spp - 1, next.first, next.first + next.spp - 1));
  }

  std::uint64_t total = 0;
  double seconds = 0.0;
  for (const ExrPart& p : parts) {
    total += p.spp;
    seconds += headerNumber(p.header, p.path, "phosphor:seconds", "0");
  }
  std::vector<float> merged(a.pixels.size());
  for (std::size_t i = 0; i < merged.size(); ++i) {
    double sum = 0.0;
    for (const ExrPart& p : parts) sum += double(p.spp) * double(p.pixels[i]);
    merged[i] = float(sum / double(total));
  }
  ExrHeader header = a.header;
  for (const char* key : {"phosphor:spp", "phosphor:sppMin", "phosphor:sppMax"}) header.set(key, countValue(total));
  header.set("phosphor:firstSample", countValue(parts[order[0]].first));
  header.set("phosphor:seconds", float(seconds));
  std::vector<std::string> names;
  for (const ExrPart& p : parts) names.push_back(fs::path(p.path).filename().string());
  header.set("phosphor:mergedFrom", fmt::format("{}", fmt::join(names, ", ")));

  fs::path staging = files.stagingPath(output);
  writeExrFile(staging, header, merged);  // on failure, files removes the staged file
  files.commit();
  if (!quiet)
    fmt::print(stderr, "phosphor: merged {} parts, {} spp (samples {}–{}) -> {}\n", parts.size(), total,
               parts[order[0]].first, parts[order[0]].first + total - 1, output);
}

}  // namespace

CLI::App* addMergeCommand(CLI::App& app, MergeCommandOptions& o) {
  CLI::App* c = app.add_subcommand("merge", "Combine the parts of a split render (.exr) or measurement (.json)");
  c->add_option("parts", o.parts, "The parts (rendered with --first-sample)")->required();
  c->add_option("-o,--output", o.output, "The merged image or results")->required();
  c->add_flag("-q,--quiet", o.quiet, "No summary line");
  return c;
}

int runMerge(const std::vector<std::string>& parts, const std::string& output, bool quiet,
             const std::string& outputRoot) {
  if (parts.size() < 2) throw std::runtime_error("merge needs at least two parts");
  fs::path ext = fs::path(output).extension();
  for (const std::string& p : parts)
    if (fs::path(p).extension() != ext)
      throw std::runtime_error(p + ": every part and the output must be of one kind (.exr images or .json sensors)");
  if (ext != ".exr" && ext != ".json")
    throw std::runtime_error(output + ": merge writes .exr images or .json sensor results");
  // -o checked before any part is read: never one of the parts.
  OutputFiles files;
  if (ext == ".exr") files.add("-o", output);
  else addIrradianceReports(files, output, {});
  for (std::size_t k = 0; k < parts.size(); ++k) files.protect(fmt::format("part {}", k + 1), parts[k]);
  if (!outputRoot.empty()) files.confineTo(outputRoot);
  files.check();
  if (ext == ".exr") {
    mergeImages(parts, output, files, quiet);
    return 0;
  }
  std::vector<IrradianceResults> results;
  for (const std::string& p : parts) results.push_back(readIrradianceJson(p));
  IrradianceResults merged = mergeIrradiance(results, parts);
  // The grid images' names come from the parts.
  OutputFiles reports;
  std::vector<std::string> grids;
  for (const IrradianceGrid& g : merged.grids) grids.push_back(g.name);
  addIrradianceReports(reports, output, grids);
  for (std::size_t k = 0; k < parts.size(); ++k) reports.protect(fmt::format("part {}", k + 1), parts[k]);
  if (!outputRoot.empty()) reports.confineTo(outputRoot);
  protectRecordedInputs(reports, merged.inputs);
  writeIrradianceReports(reports, output, merged, quiet);
  reports.commit();
  if (!quiet) fmt::print(stderr, "phosphor: merged {} sensor parts, {} spp -> {}\n", parts.size(), merged.spp, output);
  return 0;
}

}  // namespace phosphor
