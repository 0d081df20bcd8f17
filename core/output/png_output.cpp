#include "png_output.h"

#include <OpenImageIO/imageio.h>

#include <stdexcept>
#include <string>

#include "spectral/atomic_file.h"

namespace phosphor {

void writePng8(const std::filesystem::path& path, int width, int height, const std::vector<float>& rgb) {
  if (rgb.size() != std::size_t(width) * height * 3) throw std::logic_error("writePng8: pixel count mismatch");
  std::filesystem::path tmp = temporaryPathFor(path);  // hidden, no image extension
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("Software", "Phosphor");
  auto out = OIIO::ImageOutput::create("png");
  if (!out || !out->open(tmp.string(), spec) || !out->write_image(OIIO::TypeDesc::FLOAT, rgb.data()) ||
      !out->close()) {
    std::string why = out ? out->geterror() : OIIO::geterror();
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path.string() + ": cannot write the PNG: " + why);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path.string() + ": cannot move the PNG into place: " + why);
  }
}

}  // namespace phosphor
