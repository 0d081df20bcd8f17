#pragma once
// What the EXR holds (README "Output"): for a CIE observer sensor,
//   R, G, B      the colour in a linear OCIO colour space (the config's
//                scene_linear role unless one is chosen; exr_rgb_space.h),
//                converted from XYZ by OpenColorIO, with the space's
//                chromaticities in the header;
//   XYZ.X/Y/Z    absolute CIE XYZ (XYZ.Y is the luminance in cd/m²);
//   then every extra sensor channel by name (melanopic, scotopic, ...);
// for a sensor without X, Y, Z, its own channels by name. With two or more
// light groups, each group's layers follow with its name in front:
// group.<name>.R/G/B, group.<name>.XYZ.X/Y/Z, group.<name>.<extra> (the
// film's group.<name>.<channel>, integrators/light_group_channels.h); they
// add up to the beauty to float rounding. In ACES2065-1 the file is a
// SMPTE ST 2065-4 container, which allows R, G, B only (no groups).

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/render/film.h"
#include "core/render/pixel_window.h"
#include "core/scene/scene_description.h"

namespace phosphor {

struct ExrImage {
  int width = 0, height = 0;         // the image (the EXR's display window)
  std::optional<PixelWindow> crop;   // the pixels held (its data window), when not the whole image
  std::vector<std::string> channels;
  std::vector<float> pixels;  // the data window's, rows from its top, interleaved channels

  PixelWindow dataWindow() const { return crop.value_or(PixelWindow{0, 0, width, height}); }
  std::vector<std::pair<std::string, std::string>> metadata;  // phosphor:colorspace and the like
  std::optional<std::vector<float>> chromaticities;           // 8 floats: R, G, B, white (x, y)
  bool acesContainer = false;  // SMPTE ST 2065-4: half, uncompressed, acesImageContainerFlag
};

struct ExrColorOptions {
  std::optional<std::filesystem::path> config;  // else $OCIO, else data/ocio/config.ocio
  std::optional<std::string> colorspace;        // else the config's scene_linear role
};

// Throws std::runtime_error listing the config's colour spaces when the
// name does not exist, and its scene-linear ones when the space is data or
// not linear.
void validateExrColorOptions(const ExrColorOptions& options);

// The film's window (a crop) becomes the data window; the image, the display window.
ExrImage exrImageFromFilm(const Film& film, const ExrColorOptions& options);

// The light groups whose channels the film holds, in its order (none for
// a render of one group).
std::vector<std::string> lightGroupsOf(const Film& film);

// The per-pixel sample count, written only when the counts differ (an
// interrupted render).
inline constexpr const char* kSampleCountChannel = "phosphor.sampleCount";

// The EXR channel that holds a film channel: XYZ.X, XYZ.Y, XYZ.Z for a CIE
// observer's X, Y, Z; the film channel's own name otherwise.
std::string exrChannelOf(const Film& film, const std::string& filmChannel);

}  // namespace phosphor
