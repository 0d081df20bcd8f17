#pragma once
// What a lighting-study measurement produces: per sensor point, the mean
// and standard error of every lighting channel (spectral/alpha_opic.h):
// illuminance in lx ("photopic"), the five α-opic irradiances in W·m⁻², and
// optional spectral bins in W·m⁻²·nm⁻¹; the α-opic equivalent daylight
// illuminances follow from the α-opic irradiances (edi()).

#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/math.h"
#include "core/scene/scene_inputs.h"

namespace phosphor {

struct IrradianceReading {
  std::string sensor;       // the point's or the grid's name
  int row = 0, column = 0;  // within its grid; 0, 0 for a point
  Vec3 position{0.0f}, normal{0.0f};
  std::vector<double> mean, standardError;  // per channel
  // The mean of each independent batch (integrators/irradiance/
  // irradiance_measurement.h), batchMeans[c * batches + b] for channel c:
  // what the standard error comes from, kept so that merge can pool parts.
  std::vector<double> batchMeans;
  std::uint64_t samples = 0;
};

struct IrradianceGrid {
  std::string name;
  int rows = 0, columns = 0;
  std::size_t first = 0;  // index of its (row 0, column 0) reading; rows follow row by row
};

struct IrradianceResults {
  // With two or more light groups (README "Light groups"), `channels` holds
  // the combined channels first, then the same channels once per group, in
  // `groups` order, named "group.<name>.<channel>"; every reading's mean,
  // standardError and batchMeans follow the same order. One group: no
  // group channels, and `groups` is empty.
  std::vector<std::string> channels, units;
  std::vector<std::string> groups;
  std::array<double, 5> daylightEfficacy{};  // K_α,v^D65 in W/lm, kAlphaOpicChannels order
  std::array<int, 5> alphaOpicChannel{};     // index of each α-opic channel in `channels`
  int photopicChannel = 0;
  std::vector<IrradianceReading> readings;
  std::vector<IrradianceGrid> grids;
  int spp = 0;
  int batches = 0;  // independent randomisations; spp is a multiple of it
  std::uint32_t firstSample = 0, seed = 0;
  double seconds = 0.0;
  std::string wavelengths;
  // The other settings that change the estimate; merge refuses parts that
  // differ in any ("maxDepth", "branches", "dispersion", "technique", "cmisEpsilon").
  std::vector<std::pair<std::string, std::string>> settings;
  InputHashes inputs;  // the scene and the files it read (core/scene/scene_inputs.h)

  // The channels of the combined value (and of each group).
  std::size_t combinedChannels() const { return channels.size() / (1 + groups.size()); }
  // Index of combined channel c in group g's block (g < 0: the combined value).
  std::size_t channelOf(std::size_t c, int group = -1) const {
    return group < 0 ? c : c + combinedChannels() * std::size_t(1 + group);
  }
  // Illuminance in lx, of the combined light or of group g.
  double illuminance(const IrradianceReading& r, int group = -1) const {
    return r.mean[channelOf(std::size_t(photopicChannel), group)];
  }

  // α-opic equivalent daylight (D65) illuminance in lx, and its standard
  // error, of the combined light or of group g.
  double edi(const IrradianceReading& r, int alpha, int group = -1) const {
    return r.mean[channelOf(std::size_t(alphaOpicChannel[alpha]), group)] / daylightEfficacy[alpha];
  }
  double ediError(const IrradianceReading& r, int alpha, int group = -1) const {
    return r.standardError[channelOf(std::size_t(alphaOpicChannel[alpha]), group)] / daylightEfficacy[alpha];
  }
};

// A reading's mean and standard error from its `batches` batch means of
// equal sample counts: the mean of the batch means (which is the mean of
// all the samples) and their sample standard deviation over √batches. The
// batch means are independent and identically distributed, so this is
// honest however well each batch's own samples are stratified; it has
// batches − 1 degrees of freedom (for 95 % use Student's t, 2.131 at 16).
inline void meanAndErrorFromBatches(IrradianceReading& r, int batches) {
  const std::size_t channels = r.batchMeans.size() / std::size_t(batches);
  r.mean.assign(channels, 0.0);
  r.standardError.assign(channels, 0.0);
  for (std::size_t c = 0; c < channels; ++c) {
    const double* m = &r.batchMeans[c * std::size_t(batches)];
    double mean = 0.0, squares = 0.0;
    for (int b = 0; b < batches; ++b) mean += m[b] / double(batches);
    for (int b = 0; b < batches; ++b) squares += (m[b] - mean) * (m[b] - mean);
    r.mean[c] = mean;
    r.standardError[c] = batches > 1 ? std::sqrt(squares / double(batches - 1) / double(batches)) : 0.0;
  }
}

}  // namespace phosphor
