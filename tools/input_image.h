#pragma once
// Opens an image given on the command line (compare, merge, resume): refuses
// what is not a regular file before OpenImageIO touches it (a FIFO would
// block, /dev/zero never end), and a header whose pixels would not fit the
// input limit (spectral/input_files.h), before any pixel is allocated.

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "core/render/pixel_window.h"

namespace phosphor {

// Never null: a failure throws, naming the file.
std::unique_ptr<OIIO::ImageInput> openInputImage(const std::filesystem::path& path);

// The two windows of an image as Phosphor writes them: the image (the EXR's
// display window, from pixel (0, 0)) and the pixels the file holds (its
// data window: a crop's, else the whole image).
struct ImageWindows {
  int width = 0, height = 0;
  PixelWindow data;
  bool operator==(const ImageWindows&) const = default;
};

// Throws, naming the file, for a display window that does not start at
// (0, 0) or a data window that does not lie inside it.
ImageWindows imageWindows(const OIIO::ImageSpec& spec, const std::filesystem::path& path);
// "the whole 16x16 image" or "the crop [4, 4, 12, 12] of a 16x16 image".
std::string describeWindows(const ImageWindows& windows);

// A number of a render's header (phosphor:spp, phosphor:seconds, ...);
// `fallback` when the key is absent (nullptr: an error). A malformed value
// (a hand-edited header) is an error naming the file and the key.
double headerNumber(const OIIO::ImageSpec& spec, const std::filesystem::path& path, const char* key,
                    const char* fallback = nullptr);
// The same, a count: a whole number in [0, 2^53].
std::uint64_t headerCount(const OIIO::ImageSpec& spec, const std::filesystem::path& path, const char* key,
                          const char* fallback = nullptr);

}  // namespace phosphor
