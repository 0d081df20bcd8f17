#pragma once
// What Phosphor asks of OpenImageIO: reading images of any format for
// textures, its texture system, its named colour maps and its text. They
// live in a module, libphosphor_oiio.so beside the executable, loaded the
// first time one is needed: OpenImageIO brings 260 shared libraries whose
// loading took 0.3 s of every start, and a render without textures, a
// false-colour image or a grid image needs none of them (README,
// "Start-up"). EXRs and PNGs go through OpenEXR and libpng directly.
//
// The interface passes plain buffers only, so the module holds nothing of
// Phosphor but its OpenImageIO calls.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phosphor {

// Interleaved RGB floats, rows from the top.
struct RgbCanvas {
  int width = 0, height = 0;
  std::vector<float> rgb;
};

struct TextBox {
  int width = 0, height = 0;
};

enum class TextAlignX { Left, Center };
enum class TextAlignY { Baseline, Center };

// An image read whole: RGB floats (grey images repeated in all three),
// alpha unassociated and dropped.
struct DecodedImage {
  int width = 0, height = 0, channels = 0;  // channels: as stored
  bool integerPixels = false;               // 8- or 16-bit (sRGB-encoded by convention)
  std::vector<float> rgb;
};

struct ImageProbe {
  int width = 0, height = 0, channels = 0;
  bool integerPixels = false;
};

// A texture file opened in the shared texture system: bilinear on the
// finest level, periodic, s right and t down from the first row.
class TextureSampler {
 public:
  virtual ~TextureSampler() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  // False (and out untouched) when the lookup fails.
  virtual bool lookup(float s, float t, float out[3]) const = 0;
};

class ImageLibrary {
 public:
  virtual ~ImageLibrary() = default;

  // Only the reader the extension names: OpenImageIO's open() would try
  // every reader on a file the right one refuses, reading it all. Throw
  // std::runtime_error with the reason (the caller names the file).
  virtual ImageProbe probe(const std::filesystem::path& file) const = 0;
  virtual DecodedImage read(const std::filesystem::path& file) const = 0;
  // A tiled (64²), MIP-mapped float EXR of linear RGB, periodic wrap.
  virtual void writeTexture(const DecodedImage& linear, const std::filesystem::path& target) const = 0;
  virtual std::unique_ptr<TextureSampler> openTexture(const std::filesystem::path& tiled) const = 0;

  // The map's linear RGB at each position in [0, 1] ("turbo", "viridis", ...).
  virtual std::vector<float> colorMap(const std::vector<float>& positions, const std::string& map) const = 0;
  // Nothing when the font is not found.
  virtual std::optional<TextBox> textSize(const std::string& text, int size, const char* font) const = 0;
  // False when the font is not found.
  virtual bool drawText(RgbCanvas& canvas, int x, int y, const std::string& text, int size, const char* font,
                        const float colour[3], TextAlignX alignX, TextAlignY alignY) const = 0;
};

// Loads the module on first use (thread-safe). Throws std::runtime_error
// naming the module file when it is missing or does not load.
const ImageLibrary& imageLibrary();

// The exported entry point, "phosphorImageLibrary".
using ImageLibraryEntry = const ImageLibrary* (*)();

}  // namespace phosphor
