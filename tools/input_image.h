#pragma once
// Opens an EXR given on the command line (compare, merge, resume, relight):
// refuses what is not a regular file before OpenEXR touches it (a FIFO would
// block, /dev/zero never end), and a header whose pixels would not fit the
// input limit (spectral/input_files.h), before any pixel is allocated.

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/output/exr_file.h"
#include "core/render/pixel_window.h"

namespace phosphor {

// Throw, naming the file: not an .exr, not a regular file, too large, or
// not readable (exr_file.h).
ExrHeader readInputHeader(const std::filesystem::path& path);
ExrPixels readInputImage(const std::filesystem::path& path);

// The two windows of an image as Phosphor writes them: the image (the EXR's
// display window, from pixel (0, 0)) and the pixels the file holds (its
// data window: a crop's, else the whole image).
struct ImageWindows {
  int width = 0, height = 0;
  PixelWindow data;
  bool operator==(const ImageWindows&) const = default;
};

ImageWindows imageWindows(const ExrHeader& header);
// "the whole 16x16 image" or "the crop [4, 4, 12, 12] of a 16x16 image".
std::string describeWindows(const ImageWindows& windows);

// A number of a render's header (phosphor:spp, phosphor:seconds, ...);
// `fallback` when the key is absent (nullptr: an error). A malformed value
// (a hand-edited header) is an error naming the file and the key.
double headerNumber(const ExrHeader& header, const std::filesystem::path& path, const char* key,
                    const char* fallback = nullptr);
// The same, a count: a whole number in [0, 2^53].
std::uint64_t headerCount(const ExrHeader& header, const std::filesystem::path& path, const char* key,
                          const char* fallback = nullptr);

}  // namespace phosphor
