#pragma once
// An RGB image texture, looked up through OpenImageIO's shared
// TextureSystem, which lives in the module core/render/shared/image_library.h
// loads on the first texture. The colour returned is linear Rec.709 (D65), the space of
// the texture basis (spectral/srgb_basis.h).
//
// Loading (once, when the material is built):
//   - The file is read with OpenImageIO (PNG, JPEG, EXR, TIFF, ...), alpha
//     unassociated and then dropped; one or two channels are grey.
//   - Integer pixels (8- and 16-bit PNG, JPEG, TIFF) are sRGB-encoded: they
//     are decoded by OpenColorIO, "sRGB - Texture" to "Linear Rec.709
//     (sRGB)", with the config of $OCIO, else Phosphor's
//     (data/ocio/config.ocio; spectral/data_directory.h ocioConfigPath).
//     Half and float pixels (EXR) are taken as linear Rec.709 already.
//   - The linear float image is written once as a tiled, MIP-mapped float
//     EXR (ImageLibrary::writeTexture, OpenImageIO's make_texture) into the cache folder
//     $TMPDIR/phosphor-textures-<uid>/, named by a hash of the source file's
//     bytes (and, for sRGB pixels, of the config's), written to a temporary
//     name and renamed, so concurrent processes and edited files are safe.
//     The TextureSystem reads that file; its handle is resolved here.
//
// Lookup: rgb(uv) is bilinear on the finest level (no MIP mapping, zero
// derivatives), periodic in both directions; uv (0, 0) is the bottom-left
// corner of the image and (1, 1) the top-right (the OBJ convention), texel
// centres at ((i + ½)/width, 1 − (j + ½)/height) for row j from the top.
// No allocation and no string lookup: the handle is stored and each thread's
// TextureSystem info is fetched once per thread. One virtual call per
// lookup (into the module), as OpenImageIO's texture() always was.

#include <filesystem>
#include <memory>

#include "core/math.h"

namespace phosphor {

class RgbTexture {
 public:
  // Throws std::invalid_argument naming the file and the reason when it is
  // missing or cannot be read or converted.
  static std::shared_ptr<const RgbTexture> load(const std::filesystem::path& file);

  ~RgbTexture();
  RgbTexture(const RgbTexture&) = delete;
  RgbTexture& operator=(const RgbTexture&) = delete;

  // Linear Rec.709 at uv (not clamped: an EXR may hold values outside [0, 1]).
  Vec3 rgb(Vec2 uv) const;

  int width() const { return width_; }
  int height() const { return height_; }
  // Whether the file's pixels were sRGB-decoded (integer formats).
  bool decodedFromSrgb() const { return decodedFromSrgb_; }
  const std::filesystem::path& source() const { return source_; }
  // The tiled linear EXR the TextureSystem reads.
  const std::filesystem::path& cacheFile() const { return cacheFile_; }

 private:
  struct Lookup;
  RgbTexture() = default;

  std::unique_ptr<Lookup> lookup_;
  int width_ = 0, height_ = 0;
  bool decodedFromSrgb_ = false;
  std::filesystem::path source_, cacheFile_;
};

}  // namespace phosphor
