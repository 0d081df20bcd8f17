#include "core/output/exr_rgb_space.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/output/known_rgb_spaces.h"
#include "spectral/text.h"

namespace OCIO = OCIO_NAMESPACE;

namespace phosphor {
namespace {

std::string linearSpaces(const OCIO::ConstConfigRcPtr& config) {
  std::vector<std::string> names;
  for (int i = 0; i < config->getNumColorSpaces(); ++i) {
    OCIO::ConstColorSpaceRcPtr cs = config->getColorSpace(config->getColorSpaceNameByIndex(i));
    if (cs && !cs->isData() && std::string(cs->getEncoding()) == "scene-linear") names.emplace_back(cs->getName());
  }
  return joinNames(names);
}

std::array<double, 3> times(const std::array<double, 9>& m, const std::array<double, 3>& v) {
  return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
          m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
}

// Whether `toXyz` is the matrix `m`: colours from dark to bright, near
// grey and saturated, checked to 1e-4 of their size. A transfer curve (the
// sRGB one, a log) fails by orders of magnitude more.
bool isMatrix(const OCIO::ConstCPUProcessorRcPtr& toXyz, const std::array<double, 9>& m) {
  const std::array<double, 3> colours[] = {{0.18, 0.18, 0.18}, {0.9, 0.3, 0.05}, {0.02, 0.4, 3.0}};
  for (const auto& c : colours)
    for (double scale : {0.01, 1.0, 50.0}) {
      std::array<double, 3> v = {c[0] * scale, c[1] * scale, c[2] * scale};
      float f[3] = {float(v[0]), float(v[1]), float(v[2])};
      toXyz->applyRGB(f);
      std::array<double, 3> want = times(m, v);
      double size = std::max({std::abs(want[0]), std::abs(want[1]), std::abs(want[2])});
      for (int k = 0; k < 3; ++k)
        if (!(std::abs(f[k] - want[k]) <= 1e-4 * size)) return false;
    }
  return true;
}

}  // namespace

ExrRgbSpace describeExrRgbSpace(const OCIO::ConstConfigRcPtr& config, const std::filesystem::path& path,
                                const std::string& name, const std::string& xyzSpace) {
  OCIO::ConstColorSpaceRcPtr cs = config->getColorSpace(name.c_str());
  if (!cs) {
    std::vector<std::string> names;
    for (int i = 0; i < config->getNumColorSpaces(); ++i) names.emplace_back(config->getColorSpaceNameByIndex(i));
    throw std::runtime_error(path.string() + ": no colour space '" + name + "' (colour spaces: " + joinNames(names) +
                             ")");
  }
  const std::string where = path.string() + ": colour space '" + name + "' ";
  const std::string choose = "; an EXR's R, G, B hold linear light (scene-linear spaces: " + linearSpaces(config) + ")";
  if (cs->isData()) throw std::runtime_error(where + "is data (isdata), never converted" + choose);
  const std::string encoding = cs->getEncoding();
  if (!encoding.empty() && encoding != "scene-linear" && encoding != "display-linear")
    throw std::runtime_error(where + "is not linear (encoding " + encoding + ")" + choose);

  ExrRgbSpace space;
  space.name = cs->getName();
  OCIO::ConstCPUProcessorRcPtr toXyz;
  try {
    toXyz = config->getProcessor(space.name.c_str(), xyzSpace.c_str())->getDefaultCPUProcessor();
  } catch (const OCIO::Exception& e) {
    throw std::runtime_error(where + "has no conversion to '" + xyzSpace + "': " + e.what());
  }
  for (int j = 0; j < 3; ++j) {
    float column[3] = {0, 0, 0};
    column[j] = 1.0f;
    toXyz->applyRGB(column);
    for (int r = 0; r < 3; ++r) space.toXyzD65[3 * r + j] = column[r];
  }
  if (!isMatrix(toXyz, space.toXyzD65))
    throw std::runtime_error(where + "is not linear (its conversion to XYZ is not a matrix)" + choose);

  for (const KnownRgbSpace& known : kKnownRgbSpaces) {
    double worst = 0.0;
    for (int k = 0; k < 9; ++k) worst = std::max(worst, std::abs(known.toXyzD65[k] - space.toXyzD65[k]));
    if (worst < 1e-4) {
      std::copy(std::begin(known.chromaticities), std::end(known.chromaticities), space.chromaticities.begin());
      space.acesContainer = known.acesContainer;
      return space;
    }
  }
  const std::array<double, 3> corners[4] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  for (int i = 0; i < 4; ++i) {
    std::array<double, 3> xyz = times(space.toXyzD65, corners[i]);
    double sum = xyz[0] + xyz[1] + xyz[2];
    space.chromaticities[2 * i] = float(xyz[0] / sum);
    space.chromaticities[2 * i + 1] = float(xyz[1] / sum);
  }
  return space;
}

}  // namespace phosphor
