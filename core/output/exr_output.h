#pragma once
// Writes a film to a float EXR through OpenImageIO: one channel per sensor
// channel (X, Y, Z for a CIE observer) in absolute units, and the render's
// metadata as typed attributes (image_metadata.h: "phosphor:spp" an int). The write is atomic:
// the image goes to a temporary file beside the target, which is renamed
// over it only once complete, so a crash never leaves a truncated EXR under
// the final name.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/output/exr_layers.h"
#include "core/output/image_metadata.h"
#include "core/render/film.h"

namespace phosphor {

// Storage of the EXR: compression "zip" (default, lossless), "piz"
// (lossless), "dwaa" (lossy, and by the EXR library's design only on
// channels named R, G, B and Y; the XYZ layers stay exact) or "none"; half
// or float pixels. Half pixels clamp at ±65504 (the count goes in the
// metadata as phosphor:halfClampedValues), so no value becomes Inf. An
// ACES container (ExrImage::acesContainer) is always half and uncompressed,
// as SMPTE ST 2065-4 requires.
struct ExrStorage {
  std::string compression = "zip";
  bool half = false;
};

// Throws std::runtime_error for an unknown compression, listing the valid ones.
void validateExrStorage(const ExrStorage& storage);

// Throws std::runtime_error naming the file on failure. Non-finite values
// never reach the film, and are checked again here.
void writeExr(const std::filesystem::path& path, const ExrImage& image, const ImageMetadata& metadata,
              const ExrStorage& storage = {});
// The film's own channels, as they are.
void writeExr(const std::filesystem::path& path, const Film& film, const ImageMetadata& metadata);

}  // namespace phosphor
