#pragma once
// Writes a film to a float EXR through OpenImageIO: one channel per sensor
// channel (X, Y, Z for a CIE observer) in absolute units, and the render's
// metadata as string attributes ("phosphor:spp", ...). The write is atomic:
// the image goes to a temporary file beside the target, which is renamed
// over it only once complete, so a crash never leaves a truncated EXR under
// the final name.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/exr_layers.h"
#include "core/film.h"

namespace phosphor {

using ImageMetadata = std::vector<std::pair<std::string, std::string>>;

// Throws std::runtime_error naming the file on failure. Non-finite values
// never reach the film, and are checked again here.
void writeExr(const std::filesystem::path& path, const ExrImage& image, const ImageMetadata& metadata);
// The film's own channels, as they are.
void writeExr(const std::filesystem::path& path, const Film& film, const ImageMetadata& metadata);

}  // namespace phosphor
