#include "irradiance_merge.h"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/render/sample_range.h"
#include "core/scene/scene_description.h"
#include "spectral/alpha_opic.h"
#include "spectral/input_files.h"

namespace phosphor {

IrradianceResults readIrradianceJson(const std::filesystem::path& path) {
  std::string text = readInputFile(path, "sensor results file", kMaxJsonBytes);
  IrradianceResults res;
  try {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
    // Counts as whole numbers in their ranges: nlohmann would wrap 1e300
    // or -1 into an unsigned field without a word.
    auto count = [&](const nlohmann::ordered_json& v, const char* key, double lo, double hi) {
      if (!v.is_number_integer() || v.get<double>() < lo || v.get<double>() > hi)
        throw std::runtime_error(fmt::format("'{}' is {}, not a whole number in [{}, {}]", key, v.dump(), lo, hi));
      return v.get<std::int64_t>();
    };
    res.spp = int(count(j.at("spp"), "spp", 1, 2147483647));
    if (!j.contains("batches"))
      throw std::runtime_error("no \"batches\" recorded (an older Phosphor, whose standard errors used the i.i.d. "
                               "formula and cannot be merged honestly): measure it again");
    res.batches = int(count(j.at("batches"), "batches", 2, double(res.spp)));
    if (res.spp % res.batches != 0)
      throw std::runtime_error(fmt::format("spp {} is not a multiple of its {} batches", res.spp, res.batches));
    res.firstSample = std::uint32_t(count(j.at("firstSample"), "firstSample", 0, 4294967295.0));
    if (j.contains("settings"))
      for (const auto& [key, value] : j.at("settings").items()) res.settings.push_back({key, value.get<std::string>()});
    res.seed = j.at("seed");
    res.seconds = j.at("seconds");
    res.wavelengths = j.at("wavelengths");
    if (j.contains("groups"))
      for (const auto& g : j.at("groups")) res.groups.push_back(g.get<std::string>());
    if (res.groups.size() == 1) throw std::runtime_error("\"groups\" lists one light group: with one there are none");
    if (j.contains("inputs"))
      for (const auto& f : j.at("inputs")) res.inputs.push_back({f.at("file"), f.at("fnv1a64")});
    for (int a = 0; a < 5; ++a) res.daylightEfficacy[a] = j.at("alphaOpicDaylightEfficacy_W_per_lm").at(kAlphaOpicChannels[a]);
    for (const auto& r : j.at("readings")) {
      IrradianceReading reading;
      reading.sensor = r.at("sensor");
      reading.row = r.at("row");
      reading.column = r.at("column");
      for (int k = 0; k < 3; ++k) {
        reading.position[k] = r.at("position")[k];
        reading.normal[k] = r.at("normal")[k];
      }
      reading.samples = std::uint64_t(count(r.at("samples"), "samples", double(res.spp), double(res.spp)));
      bool first = res.readings.empty();
      for (const auto& [name, v] : r.at("values").items()) {
        if (name.size() > 4 && name.compare(name.size() - 4, 4, "_edi") == 0) continue;  // derived
        if (first) {
          res.channels.push_back(name);
          res.units.push_back(v.at("units"));
        }
        reading.mean.push_back(v.at("mean"));
        reading.standardError.push_back(v.at("standardError"));
        const auto& batchMeans = v.at("batchMeans");
        if (!batchMeans.is_array() || batchMeans.size() != std::size_t(res.batches))
          throw std::runtime_error(fmt::format("'{}' of reading {} has {} batch means, not {}", name,
                                               res.readings.size(), batchMeans.is_array() ? batchMeans.size() : 0,
                                               res.batches));
        for (const auto& m : batchMeans) reading.batchMeans.push_back(m.get<double>());
      }
      if (reading.mean.size() != res.channels.size())
        throw std::runtime_error("readings have different channels");
      res.readings.push_back(std::move(reading));
    }
    std::size_t first = 0;
    for (const auto& g : j.at("grids")) {
      IrradianceGrid grid{g.at("name"), g.at("rows"), g.at("columns"), 0};
      while (first < res.readings.size() && res.readings[first].sensor != grid.name) ++first;
      grid.first = first;
      res.grids.push_back(grid);
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": not Phosphor sensor results: " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
  auto index = [&](const std::string& name) {
    auto it = std::find(res.channels.begin(), res.channels.end(), name);
    if (it == res.channels.end()) throw std::runtime_error(path.string() + ": no channel '" + name + "'");
    return int(it - res.channels.begin());
  };
  // The group channels repeat the combined ones, in order (irradiance_results.h).
  if (res.channels.size() % (1 + res.groups.size()) != 0)
    throw std::runtime_error(path.string() + ": its channels do not split into its light groups");
  for (std::size_t g = 0; g < res.groups.size(); ++g)
    for (std::size_t c = 0; c < res.combinedChannels(); ++c)
      if (res.channels[res.channelOf(c, int(g))] != kLightGroupPrefix + res.groups[g] + "." + res.channels[c])
        throw std::runtime_error(path.string() + ": channel " + res.channels[res.channelOf(c, int(g))] + " is not " +
                                 kLightGroupPrefix + res.groups[g] + "." + res.channels[c]);
  res.photopicChannel = index("illuminance");
  for (int a = 0; a < 5; ++a) res.alphaOpicChannel[a] = index(kAlphaOpicChannels[a]);
  return res;
}

IrradianceResults mergeIrradiance(const std::vector<IrradianceResults>& parts, const std::vector<std::string>& names) {
  if (parts.empty()) throw std::runtime_error("nothing to merge");
  IrradianceResults out = parts[0];
  std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const IrradianceResults& r = parts[p];
    if (r.channels != out.channels || r.groups != out.groups || r.readings.size() != out.readings.size())
      throw std::runtime_error(names[p] + ": its sensors or channels differ from " + names[0] + "'s");
    // Parts of one measurement read the same scene and files, byte for byte.
    std::string change =
        r.inputs.empty() || out.inputs.empty()
            ? "no content hashes of the inputs are recorded in " + names[r.inputs.empty() ? p : 0] + " (an older Phosphor?)"
            : describeInputChange(r.inputs, out.inputs, "in " + names[p], "in " + names[0]);
    if (!change.empty()) throw std::runtime_error(names[p] + ": cannot merge: " + change);
    if (r.seed != out.seed || r.wavelengths != out.wavelengths)
      throw std::runtime_error(names[p] + ": seed or wavelength sampler differ from " + names[0] + "'s");
    if (r.batches != out.batches)
      throw std::runtime_error(fmt::format("{}: {} batches, but {} has {}: parts of one measurement share them",
                                           names[p], r.batches, names[0], out.batches));
    if (r.settings != out.settings) {
      auto shown = [](const IrradianceResults& x) {
        std::string s;
        for (const auto& [k, v] : x.settings) s += (s.empty() ? "" : ", ") + k + " " + v;
        return s.empty() ? std::string("none recorded") : s;
      };
      throw std::runtime_error(names[p] + ": its settings (" + shown(r) + ") differ from " + names[0] + "'s (" +
                               shown(out) + ")");
    }
    for (std::size_t i = 0; i < r.readings.size(); ++i)
      if (r.readings[i].sensor != out.readings[i].sensor || r.readings[i].row != out.readings[i].row ||
          r.readings[i].column != out.readings[i].column)
        throw std::runtime_error(names[p] + ": its sensor points differ from " + names[0] + "'s");
    requireSampleRange(r.firstSample, std::uint64_t(std::max(r.spp, 0)), names[p]);
    ranges.push_back({r.firstSample, r.firstSample + std::uint64_t(r.spp)});
  }
  std::vector<std::size_t> order(parts.size());
  for (std::size_t p = 0; p < order.size(); ++p) order[p] = p;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ranges[a] < ranges[b]; });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (ranges[order[k]].first < ranges[order[k - 1]].second)
      throw std::runtime_error(fmt::format("{} and {} overlap: samples {}–{} and {}–{}", names[order[k - 1]],
                                           names[order[k]], ranges[order[k - 1]].first, ranges[order[k - 1]].second - 1,
                                           ranges[order[k]].first, ranges[order[k]].second - 1));

  out.spp = 0;
  out.seconds = 0.0;
  out.firstSample = std::uint32_t(ranges[order[0]].first);
  for (const IrradianceResults& r : parts) {
    out.spp += r.spp;
    out.seconds += r.seconds;
  }
  for (std::size_t i = 0; i < out.readings.size(); ++i) {
    IrradianceReading& m = out.readings[i];
    double n = 0.0;
    for (const IrradianceResults& r : parts) n += double(r.readings[i].samples);
    m.samples = std::uint64_t(n);
    // Every batch holds the same share of each part's samples, so the
    // sample-count weights are the same for every batch.
    std::fill(m.batchMeans.begin(), m.batchMeans.end(), 0.0);
    for (const IrradianceResults& r : parts) {
      const double weight = double(r.readings[i].samples) / n;
      for (std::size_t k = 0; k < m.batchMeans.size(); ++k) m.batchMeans[k] += weight * r.readings[i].batchMeans[k];
    }
    meanAndErrorFromBatches(m, out.batches);
  }
  return out;
}

}  // namespace phosphor
