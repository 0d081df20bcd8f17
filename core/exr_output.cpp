#include "exr_output.h"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <cmath>
#include <stdexcept>

namespace phosphor {

void writeExr(const std::filesystem::path& path, const Film& film, const ImageMetadata& metadata) {
  std::vector<float> pixels = film.meanImage();
  for (float v : pixels)
    if (!std::isfinite(v)) throw std::logic_error("non-finite value reached the film");

  OIIO::ImageSpec spec(film.width(), film.height(), static_cast<int>(film.channelCount()),
                       OIIO::TypeDesc::FLOAT);
  spec.channelnames = film.channels();
  spec.attribute("compression", "zip");
  for (const auto& [key, value] : metadata) spec.attribute(key, value);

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
