#pragma once
// What a lighting-study measurement produces: per sensor point, the mean
// and standard error of every lighting channel (spectral/alpha_opic.h):
// illuminance in lx ("photopic"), the five α-opic irradiances in W·m⁻², and
// optional spectral bins in W·m⁻²·nm⁻¹; the α-opic equivalent daylight
// illuminances follow from the α-opic irradiances (edi()).

#include <array>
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
  std::uint64_t samples = 0;
};

struct IrradianceGrid {
  std::string name;
  int rows = 0, columns = 0;
  std::size_t first = 0;  // index of its (row 0, column 0) reading; rows follow row by row
};

struct IrradianceResults {
  std::vector<std::string> channels, units;
  std::array<double, 5> daylightEfficacy{};  // K_α,v^D65 in W/lm, kAlphaOpicChannels order
  std::array<int, 5> alphaOpicChannel{};     // index of each α-opic channel in `channels`
  int photopicChannel = 0;
  std::vector<IrradianceReading> readings;
  std::vector<IrradianceGrid> grids;
  int spp = 0;
  std::uint32_t firstSample = 0, seed = 0;
  double seconds = 0.0;
  std::string wavelengths;
  // The other settings that change the estimate; merge refuses parts that
  // differ in any ("maxDepth", "dispersion", "technique", "cmisEpsilon").
  std::vector<std::pair<std::string, std::string>> settings;
  InputHashes inputs;  // the scene and the files it read (core/scene/scene_inputs.h)

  // α-opic equivalent daylight (D65) illuminance in lx, and its standard error.
  double edi(const IrradianceReading& r, int alpha) const {
    return r.mean[alphaOpicChannel[alpha]] / daylightEfficacy[alpha];
  }
  double ediError(const IrradianceReading& r, int alpha) const {
    return r.standardError[alphaOpicChannel[alpha]] / daylightEfficacy[alpha];
  }
};

}  // namespace phosphor
