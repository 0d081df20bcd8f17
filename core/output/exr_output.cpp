#include "exr_output.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/output/exr_file.h"
#include "spectral/atomic_file.h"

namespace phosphor {

void writeExr(const std::filesystem::path& path, const Film& film, const ImageMetadata& metadata) {
  ExrImage image;
  image.width = film.width();
  image.height = film.height();
  if (!film.holdsWholeImage()) image.crop = film.window();
  image.channels = film.channels();
  image.pixels = film.meanImage();
  writeExr(path, image, metadata);
}

void validateExrStorage(const ExrStorage& storage) {
  for (const char* c : {"zip", "piz", "dwaa", "none"})
    if (storage.compression == c) return;
  throw std::runtime_error("unknown EXR compression '" + storage.compression + "' (available: zip, piz, dwaa, none)");
}

void writeExr(const std::filesystem::path& path, const ExrImage& image, const ImageMetadata& metadata,
              const ExrStorage& chosen) {
  validateExrStorage(chosen);
  ExrStorage storage = chosen;
  // SMPTE ST 2065-4: an ACES container holds half floats, uncompressed.
  if (image.acesContainer) storage = ExrStorage{"none", true};
  std::vector<float> pixels = image.pixels;
  for (float v : pixels)
    if (!std::isfinite(v)) throw std::logic_error("non-finite value reached the film");
  // Half floats end at 65504: beyond, a value would become Inf, which an
  // image never holds. Clamp, and say how many.
  std::size_t clamped = 0;
  if (storage.half)
    for (float& v : pixels)
      if (std::abs(v) > 65504.0f) {
        v = std::copysign(65504.0f, v);
        ++clamped;
      }

  // The pixels held are the data window (a crop); the image is the display
  // window, as compositors read a crop.
  ExrHeader header;
  header.width = image.width;
  header.height = image.height;
  header.data = image.dataWindow();
  if (image.pixels.size() != header.data.pixels() * image.channels.size())
    throw std::logic_error("the EXR's pixels do not fill its data window");
  header.channels = image.channels;
  header.halfChannels.assign(image.channels.size(), storage.half);
  header.compression = storage.compression;
  header.attributes = metadata;
  for (const auto& [key, value] : image.metadata) header.attributes.emplace_back(key, value);
  if (storage.half) header.attributes.emplace_back("phosphor:halfClampedValues", countValue(clamped));
  if (image.acesContainer) header.attributes.emplace_back("acesImageContainerFlag", 1);
  if (image.chromaticities) {
    if (image.chromaticities->size() != 8) throw std::logic_error("chromaticities are 8 numbers");
    header.chromaticities.emplace();
    std::copy(image.chromaticities->begin(), image.chromaticities->end(), header.chromaticities->begin());
  }
  writeThroughTemporary(path, [&](const std::filesystem::path& tmp) {
    writeExrFile(tmp, header, pixels);
  });
}

}  // namespace phosphor
