#pragma once
// The RGB colour space of an EXR's R, G, B layers, as the file must declare
// it. A float EXR holds linear light, so a space that OpenColorIO marks as
// data (isdata) or encodes non-linearly (encoding sdr-video, log, ...), or
// whose conversion from XYZ is not a matrix, is refused: an sRGB-encoded
// float EXR would be read as linear by every compositor.
//
// The header's chromaticities are the space's own primaries and white:
// when its RGB -> CIE-XYZ-D65 matrix (measured through the config) is that
// of a space in known_rgb_spaces.h adapted to D65 by Bradford, its table
// entry (ACEScg: the AP1 primaries and the ACES white); otherwise the
// primaries as they appear in D65-referred XYZ, with the D65 white, which
// for a D65 space are its own.

#include <OpenColorIO/OpenColorIO.h>

#include <array>
#include <filesystem>
#include <string>

namespace phosphor {

struct ExrRgbSpace {
  std::string name;                     // the config's name of the space
  std::array<float, 8> chromaticities;  // red, green, blue, white (x, y)
  std::array<double, 9> toXyzD65;       // RGB -> CIE-XYZ-D65, row-major, as the config converts
  bool acesContainer = false;           // ACES2065-1: written as a SMPTE ST 2065-4 container
};

// `name` may be a role or an alias. Throws std::runtime_error naming the
// config and the space, and listing the config's scene-linear spaces.
ExrRgbSpace describeExrRgbSpace(const OCIO_NAMESPACE::ConstConfigRcPtr& config, const std::filesystem::path& configPath,
                                const std::string& name, const std::string& xyzSpace);

}  // namespace phosphor
