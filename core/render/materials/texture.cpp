#include "core/render/materials/texture.h"

#include <OpenColorIO/OpenColorIO.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "core/render/shared/image_library.h"
#include "core/render/shared/ocio_files.h"
#include "spectral/atomic_file.h"
#include "spectral/data_directory.h"
#include "spectral/input_error.h"
#include "spectral/input_files.h"

namespace OCIO = OCIO_NAMESPACE;

namespace phosphor {
namespace {

// Bump when the conversion changes, so old cache files are not reused.
constexpr const char* kCacheVersion = "phosphor-texture-1";

std::invalid_argument failure(const std::filesystem::path& file, const std::string& why) {
  return std::invalid_argument("texture '" + file.string() + "': " + why);
}

// FNV-1a (64 bit) of the cache version and of the file's hash (load() adds
// the OCIO config's for an sRGB image).
std::uint64_t contentHash(const std::filesystem::path& file) {
  std::string bytes = hashHex(hashInputFile(file, "texture", kMaxTextureBytes));
  return fnv1a64(bytes, fnv1a64(kCacheVersion));
}

std::filesystem::path cacheFolder() {
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("phosphor-textures-" + std::to_string(::getuid()));
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::invalid_argument("cannot create the texture cache folder " + dir.string() + ": " + ec.message());
  return dir;
}

// sRGB-encoded to linear Rec.709 through OpenColorIO, built once, with the
// config of ocioConfigPath(): $OCIO, else Phosphor's. (--ocio-config is an
// option of the outputs; textures are read with the scene.) Its LUTs are
// checked before OpenColorIO opens them, as for the outputs.
const OCIO::ConstCPUProcessorRcPtr& srgbDecoder() {
  static const OCIO::ConstCPUProcessorRcPtr cpu = [] {
    std::filesystem::path config = ocioConfigPath();
    try {
      OCIO::ConstConfigRcPtr cfg = loadOcioConfig(config);
      return cfg->getProcessor("sRGB - Texture", "Linear Rec.709 (sRGB)")->getDefaultCPUProcessor();
    } catch (const OCIO::Exception& e) {
      throw std::invalid_argument("the OpenColorIO config " + config.string() +
                                  " cannot decode sRGB textures ('sRGB - Texture' to 'Linear Rec.709 (sRGB)'): " +
                                  e.what());
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(e.what());
    }
  }();
  return cpu;
}

// Reads `file`, makes it three linear float channels and writes the tiled
// MIP-mapped EXR `target` (through a temporary name).
void convert(const std::filesystem::path& file, const std::filesystem::path& target) {
  DecodedImage rgb;
  try {
    rgb = imageLibrary().read(file);
  } catch (const std::runtime_error& e) {
    throw failure(file, std::string("cannot read the image: ") + e.what());
  }
  if (rgb.integerPixels) {
    OCIO::PackedImageDesc pixels(rgb.rgb.data(), rgb.width, rgb.height, 3);
    try {
      srgbDecoder()->apply(pixels);
    } catch (const std::invalid_argument& e) {
      throw failure(file, e.what());
    }
  }
  // A hidden temporary name with no image extension (globs for images never see it).
  std::filesystem::path temporary = temporaryPathFor(target);
  try {
    imageLibrary().writeTexture(rgb, temporary);
  } catch (const std::runtime_error& e) {
    std::error_code ec;
    std::filesystem::remove(temporary, ec);
    throw failure(file, "cannot write its texture cache " + temporary.string() + ": " + e.what());
  }
  std::error_code ec;
  std::filesystem::rename(temporary, target, ec);
  if (ec) throw failure(file, "cannot rename " + temporary.string() + ": " + ec.message());
}

}  // namespace

struct RgbTexture::Lookup {
  std::unique_ptr<TextureSampler> sampler;
};

RgbTexture::~RgbTexture() = default;

std::shared_ptr<const RgbTexture> RgbTexture::load(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw failure(file, "file not found");
  std::uint64_t hash = 0;
  try {
    hash = contentHash(file);
  } catch (const InputError& e) {
    throw failure(file, e.what());
  }
  std::shared_ptr<RgbTexture> t(new RgbTexture());
  t->source_ = file;

  // The source's format decides the decoding even when the cache is reused.
  // Only the reader its extension names (OpenImageIO's open() would try
  // every reader on a file the right one refuses, reading it all).
  ImageProbe probe;
  try {
    probe = imageLibrary().probe(file);
  } catch (const std::runtime_error& e) {
    throw failure(file, std::string("cannot read the image: ") + e.what());
  }
  t->decodedFromSrgb_ = probe.integerPixels;
  try {
    requireImageSize(file, probe.width, probe.height, probe.channels, kMaxTextureValues);
    // A decoded image depends on the config that decoded it: another $OCIO,
    // or an edited config, is another cache file.
    if (t->decodedFromSrgb_)
      hash = fnv1a64(hashHex(hashInputFile(ocioConfigPath(), "OpenColorIO config", kMaxJsonBytes)), hash);
  } catch (const InputError& e) {
    throw failure(file, e.what());
  }
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.exr", static_cast<unsigned long long>(hash));
  t->cacheFile_ = cacheFolder() / name;
  if (!std::filesystem::is_regular_file(t->cacheFile_, ec)) convert(file, t->cacheFile_);

  auto lookup = std::make_unique<Lookup>();
  try {
    lookup->sampler = imageLibrary().openTexture(t->cacheFile_);
  } catch (const std::runtime_error& e) {
    throw failure(file, e.what());
  }
  t->width_ = lookup->sampler->width();
  t->height_ = lookup->sampler->height();
  t->lookup_ = std::move(lookup);
  return t;
}

Vec3 RgbTexture::rgb(Vec2 uv) const {
  float out[3] = {0.0f, 0.0f, 0.0f};
  // The texture system's t runs down the image from its first row; uv's v runs up.
  if (!lookup_->sampler->lookup(uv.x, 1.0f - uv.y, out)) return Vec3(0.0f);
  return Vec3(out[0], out[1], out[2]);
}

}  // namespace phosphor
