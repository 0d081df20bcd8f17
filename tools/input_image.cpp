#include "input_image.h"

#include <stdexcept>

#include "spectral/input_files.h"

namespace phosphor {

std::unique_ptr<OIIO::ImageInput> openInputImage(const std::filesystem::path& path) {
  requireInputFile(path, "image", kMaxImageBytes);
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) {
    std::string why = OIIO::geterror();
    for (char& c : why)
      if (c == '\n' || c == '\r') c = ' ';
    throw std::runtime_error(path.string() + ": cannot open the image: " + why);
  }
  const OIIO::ImageSpec& spec = in->spec();
  requireImageSize(path, spec.width, spec.height, spec.nchannels);
  return in;
}

}  // namespace phosphor
