#include "input_image.h"

#include <fmt/core.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <optional>
#include <type_traits>
#include <variant>

#include "core/output/image_metadata.h"
#include "spectral/input_files.h"

namespace phosphor {

// The reader of the file's extension, by name: create() given the path
// would test the file against every reader too.
static std::unique_ptr<OIIO::ImageInput> readerFor(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  return ext.size() > 1 ? OIIO::ImageInput::create(ext.substr(1)) : nullptr;
}

std::unique_ptr<OIIO::ImageInput> openInputImage(const std::filesystem::path& path) {
  requireInputFile(path, "image", kMaxImageBytes);
  // The reader the extension names, and no other: OpenImageIO's open()
  // tries every format's reader on a file its own rejects, and some read a
  // large file through (2 GB of zeros named .exr took minutes).
  auto in = readerFor(path);
  OIIO::ImageSpec opened;
  std::string why = in ? "" : "no image reader for the extension '" + path.extension().string() + "'";
  if (in && !in->open(path.string(), opened)) {
    why = in->geterror();
    if (why.empty()) why = "not a readable " + path.extension().string() + " image";
    in.reset();
  }
  if (!in) {
    for (char& c : why)
      if (c == '\n' || c == '\r') c = ' ';
    throw std::runtime_error(path.string() + ": cannot open the image: " + why);
  }
  const OIIO::ImageSpec& spec = in->spec();
  requireImageSize(path, spec.width, spec.height, spec.nchannels);
  return in;
}

ImageWindows imageWindows(const OIIO::ImageSpec& spec, const std::filesystem::path& path) {
  ImageWindows w{spec.full_width, spec.full_height, {spec.x, spec.y, spec.x + spec.width, spec.y + spec.height}};
  if (spec.full_x != 0 || spec.full_y != 0)
    throw std::runtime_error(fmt::format("{}: its display window starts at ({}, {}), not at pixel (0, 0)",
                                         path.string(), spec.full_x, spec.full_y));
  if (w.data.x0 < 0 || w.data.y0 < 0 || w.data.x1 > w.width || w.data.y1 > w.height)
    throw std::runtime_error(fmt::format("{}: its data window [{}, {}, {}, {}] does not lie inside its {}x{} display window",
                                         path.string(), w.data.x0, w.data.y0, w.data.x1, w.data.y1, w.width, w.height));
  return w;
}

std::string describeWindows(const ImageWindows& w) {
  if (w.data == PixelWindow{0, 0, w.width, w.height}) return fmt::format("the whole {}x{} image", w.width, w.height);
  return fmt::format("the crop [{}, {}, {}, {}] of a {}x{} image", w.data.x0, w.data.y0, w.data.x1, w.data.y1, w.width,
                     w.height);
}

double headerNumber(const OIIO::ImageSpec& spec, const std::filesystem::path& path, const char* key,
                    const char* fallback) {
  // Typed (an int, a float) since issue 17; a string in round-1 files.
  std::optional<MetadataValue> value = headerValue(spec, key);
  if (value && !std::holds_alternative<std::string>(*value) && !std::holds_alternative<Matrix44>(*value)) {
    double v = std::visit([](auto x) -> double {
      if constexpr (std::is_arithmetic_v<decltype(x)>) return double(x);
      else return -1.0;
    }, *value);
    if (!std::isfinite(v) || v < 0.0)
      throw std::runtime_error(path.string() + ": " + key + " " + metadataText(*value) + " in its header is not a number");
    return v;
  }
  std::string text = value ? metadataText(*value) : std::string(fallback ? fallback : "");
  if (text.empty() && !fallback)
    throw std::runtime_error(path.string() + ": no " + key + " in its header (not a Phosphor render?)");
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v < 0.0)
    throw std::runtime_error(path.string() + ": " + key + " '" + text.substr(0, 40) + "' in its header is not a number");
  return v;
}

std::uint64_t headerCount(const OIIO::ImageSpec& spec, const std::filesystem::path& path, const char* key,
                          const char* fallback) {
  double v = headerNumber(spec, path, key, fallback);
  if (v != std::floor(v) || v > 9007199254740992.0)
    throw std::runtime_error(path.string() + ": " + key + " in its header is not a count");
  return std::uint64_t(v);
}

}  // namespace phosphor
