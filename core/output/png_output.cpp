#include "png_output.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "spectral/atomic_file.h"

namespace phosphor {
namespace {

// libpng reports errors by longjmp; the message is kept for the exception
// thrown once back in C++ frames (nothing with a destructor lives between).
struct PngWriter {
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::string error;
  ~PngWriter() { png_destroy_write_struct(&png, &info); }
};

void onError(png_structp png, png_const_charp message) {
  static_cast<PngWriter*>(png_get_error_ptr(png))->error = message;
  std::longjmp(png_jmpbuf(png), 1);
}

void onWarning(png_structp, png_const_charp) {}

// Everything libpng touches before it may longjmp is plain data, so the jump
// skips no destructor.
bool writeRows(PngWriter& w, std::FILE* file, int width, int height, const std::vector<png_bytep>& rows,
               std::vector<png_text>& text, bool srgb) {
  if (setjmp(png_jmpbuf(w.png))) return false;
  png_init_io(w.png, file);
  png_set_IHDR(w.png, w.info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // The sRGB chunk with the gAMA and cHRM that PNG readers without sRGB support use.
  if (srgb) png_set_sRGB_gAMA_and_cHRM(w.png, w.info, PNG_sRGB_INTENT_PERCEPTUAL);
  if (!text.empty()) png_set_text(w.png, w.info, text.data(), int(text.size()));
  png_write_info(w.png, w.info);
  png_write_image(w.png, const_cast<png_bytepp>(rows.data()));
  png_write_end(w.png, nullptr);
  return true;
}

}  // namespace

void writePng8(const std::filesystem::path& path, int width, int height, const std::vector<float>& rgb,
               const PngTags& tags) {
  if (rgb.size() != std::size_t(width) * height * 3) throw std::logic_error("writePng8: pixel count mismatch");
  std::vector<png_byte> bytes(rgb.size());
  for (std::size_t i = 0; i < rgb.size(); ++i) {
    float v = std::isfinite(rgb[i]) ? std::clamp(rgb[i], 0.0f, 1.0f) : 0.0f;
    bytes[i] = png_byte(std::lround(v * 255.0f));
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) rows[std::size_t(y)] = bytes.data() + std::size_t(y) * width * 3;
  std::vector<std::pair<std::string, std::string>> pairs = {{"Software", "Phosphor"}};
  pairs.insert(pairs.end(), tags.text.begin(), tags.text.end());
  std::vector<png_text> text(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    text[i].compression = PNG_TEXT_COMPRESSION_NONE;
    text[i].key = const_cast<char*>(pairs[i].first.c_str());
    text[i].text = const_cast<char*>(pairs[i].second.c_str());
  }

  writeThroughTemporary(path, [&](const std::filesystem::path& tmp) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(tmp.c_str(), "wb"), &std::fclose);
    if (!file) throw std::runtime_error(path.string() + ": cannot write the PNG: cannot create " + tmp.string());
    PngWriter w;
    w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &w, onError, onWarning);
    if (w.png) w.info = png_create_info_struct(w.png);
    if (!w.png || !w.info) throw std::runtime_error(path.string() + ": cannot write the PNG: out of memory");
    if (!writeRows(w, file.get(), width, height, rows, text, tags.srgb))
      throw std::runtime_error(path.string() + ": cannot write the PNG: " + w.error);
    if (std::fflush(file.get()) != 0 || std::ferror(file.get()))
      throw std::runtime_error(path.string() + ": cannot write the PNG: the disk refused the data");
  });
}

}  // namespace phosphor
