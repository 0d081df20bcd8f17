#include "exr_output.h"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <cmath>
#include <stdexcept>

namespace phosphor {

void writeExr(const std::filesystem::path& path, const Film& film, const ImageMetadata& metadata) {
  ExrImage image;
  image.width = film.width();
  image.height = film.height();
  image.channels = film.channels();
  image.pixels = film.meanImage();
  writeExr(path, image, metadata);
}

void writeExr(const std::filesystem::path& path, const ExrImage& image, const ImageMetadata& metadata) {
  const std::vector<float>& pixels = image.pixels;
  for (float v : pixels)
    if (!std::isfinite(v)) throw std::logic_error("non-finite value reached the film");

  OIIO::ImageSpec spec(image.width, image.height, static_cast<int>(image.channels.size()), OIIO::TypeDesc::FLOAT);
  spec.channelnames = image.channels;
  spec.attribute("compression", "zip");
  for (const auto& [key, value] : metadata) spec.attribute(key, value);
  for (const auto& [key, value] : image.metadata) spec.attribute(key, value);
  if (image.chromaticities)
    spec.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8), image.chromaticities->data());

  std::filesystem::path tmp = path;
  tmp += ".tmp-" + std::to_string(::getpid()) + ".exr";
  auto out = OIIO::ImageOutput::create("openexr");
  if (!out) throw std::runtime_error(path.string() + ": OpenImageIO has no EXR writer");
  if (!out->open(tmp.string(), spec) ||
      !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) || !out->close()) {
    std::string why = out->geterror();
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path.string() + ": cannot write the image: " + why);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path.string() + ": cannot move the finished image into place: " + why);
  }
}

}  // namespace phosphor
