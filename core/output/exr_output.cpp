#include "exr_output.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <stdexcept>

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

namespace {

// The pixels held are the data window (a crop); the image is the display
// window, as compositors read a crop. Both start at the image's top-left
// pixel (0, 0).
OIIO::ImageSpec windowedSpec(const ExrImage& image, OIIO::TypeDesc format) {
  const PixelWindow data = image.dataWindow();
  if (image.pixels.size() != data.pixels() * image.channels.size())
    throw std::logic_error("the EXR's pixels do not fill its data window");
  OIIO::ImageSpec spec(data.width(), data.height(), static_cast<int>(image.channels.size()), format);
  spec.x = data.x0;
  spec.y = data.y0;
  spec.full_x = spec.full_y = 0;
  spec.full_width = image.width;
  spec.full_height = image.height;
  return spec;
}

}  // namespace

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

  OIIO::ImageSpec spec = windowedSpec(image, storage.half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
  spec.channelnames = image.channels;
  spec.attribute("compression", storage.compression);
  for (const auto& [key, value] : metadata) setAttribute(spec, key, value);
  for (const auto& [key, value] : image.metadata) spec.attribute(key, value);
  if (storage.half) setAttribute(spec, "phosphor:halfClampedValues", countValue(clamped));
  if (image.acesContainer) spec.attribute("acesImageContainerFlag", 1);
  if (image.chromaticities)
    spec.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8), image.chromaticities->data());

  writeThroughTemporary(path, [&](const std::filesystem::path& tmp) {
    auto out = OIIO::ImageOutput::create("openexr");
    if (!out) throw std::runtime_error(path.string() + ": OpenImageIO has no EXR writer");
    if (!out->open(tmp.string(), spec) || !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) || !out->close())
      throw std::runtime_error(path.string() + ": cannot write the image: " + out->geterror());
  });
}

}  // namespace phosphor
