#include "png_output.h"

#include <OpenImageIO/imageio.h>

#include <stdexcept>
#include <string>

#include "spectral/atomic_file.h"

namespace phosphor {

void writePng8(const std::filesystem::path& path, int width, int height, const std::vector<float>& rgb,
               const PngTags& tags) {
  if (rgb.size() != std::size_t(width) * height * 3) throw std::logic_error("writePng8: pixel count mismatch");
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("Software", "Phosphor");
  if (tags.srgb) spec.attribute("oiio:ColorSpace", "sRGB");
  for (const auto& [key, value] : tags.text) spec.attribute(key, value);
  writeThroughTemporary(path, [&](const std::filesystem::path& tmp) {
    auto out = OIIO::ImageOutput::create("png");
    if (!out || !out->open(tmp.string(), spec) || !out->write_image(OIIO::TypeDesc::FLOAT, rgb.data()) ||
        !out->close())
      throw std::runtime_error(path.string() + ": cannot write the PNG: " + (out ? out->geterror() : OIIO::geterror()));
  });
}

}  // namespace phosphor
