#include "input_image.h"

#include <fmt/core.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <optional>
#include <type_traits>
#include <variant>

#include "core/output/image_metadata.h"
#include "spectral/input_files.h"

namespace phosphor {

namespace {

void requireExr(const std::filesystem::path& path) {
  requireInputFile(path, "image", kMaxImageBytes);
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".exr")
    throw std::runtime_error(path.string() + ": cannot open the image: Phosphor reads EXR images (.exr), not '" +
                             path.extension().string() + "'");
}

}  // namespace

ExrHeader readInputHeader(const std::filesystem::path& path) {
  requireExr(path);
  ExrHeader header = readExrHeader(path);
  requireImageSize(path, header.data.width(), header.data.height(), int(header.channels.size()));
  return header;
}

ExrPixels readInputImage(const std::filesystem::path& path) {
  readInputHeader(path);  // the limits, before any pixel is allocated
  return readExr(path);
}

ImageWindows imageWindows(const ExrHeader& header) { return {header.width, header.height, header.data}; }

std::string describeWindows(const ImageWindows& w) {
  if (w.data == PixelWindow{0, 0, w.width, w.height}) return fmt::format("the whole {}x{} image", w.width, w.height);
  return fmt::format("the crop [{}, {}, {}, {}] of a {}x{} image", w.data.x0, w.data.y0, w.data.x1, w.data.y1, w.width,
                     w.height);
}

double headerNumber(const ExrHeader& header, const std::filesystem::path& path, const char* key,
                    const char* fallback) {
  // Typed (an int, a float) since issue 17; a string in round-1 files.
  std::optional<MetadataValue> value = header.find(key);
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

std::uint64_t headerCount(const ExrHeader& header, const std::filesystem::path& path, const char* key,
                          const char* fallback) {
  double v = headerNumber(header, path, key, fallback);
  if (v != std::floor(v) || v > 9007199254740992.0)
    throw std::runtime_error(path.string() + ": " + key + " in its header is not a count");
  return std::uint64_t(v);
}

}  // namespace phosphor
