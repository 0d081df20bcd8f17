#include "core/render/materials/texture.h"

#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/texture.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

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

bool isIntegerFormat(OIIO::TypeDesc t) {
  switch (t.basetype) {
    case OIIO::TypeDesc::HALF:
    case OIIO::TypeDesc::FLOAT:
    case OIIO::TypeDesc::DOUBLE: return false;
    default: return true;
  }
}

// Reads `file`, makes it three linear float channels and writes the tiled
// MIP-mapped EXR `target` (through a temporary name). Returns whether the
// pixels were sRGB-decoded.
bool convert(const std::filesystem::path& file, const std::filesystem::path& target) {
  OIIO::ImageSpec readConfig;
  readConfig.attribute("oiio:UnassociatedAlpha", 1);  // colour as stored, not premultiplied
  OIIO::ImageBuf source(file.string(), 0, 0, nullptr, &readConfig);
  if (!source.read(0, 0, true, OIIO::TypeDesc::FLOAT))
    throw failure(file, "cannot read the image: " + source.geterror());
  const OIIO::ImageSpec& native = source.nativespec();
  if (native.width <= 0 || native.height <= 0 || native.nchannels <= 0 || native.depth > 1)
    throw failure(file, "not a 2D image");
  bool grey = native.nchannels < 3;
  int order[3] = {0, grey ? 0 : 1, grey ? 0 : 2};
  OIIO::ImageBuf rgb;
  if (!OIIO::ImageBufAlgo::channels(rgb, source, 3, order))
    throw failure(file, "cannot select its channels: " + rgb.geterror());
  bool srgb = isIntegerFormat(native.format);
  if (srgb) {
    OCIO::PackedImageDesc pixels(rgb.localpixels(), rgb.spec().width, rgb.spec().height, 3);
    try {
      srgbDecoder()->apply(pixels);
    } catch (const std::invalid_argument& e) {
      throw failure(file, e.what());
    }
  }
  OIIO::ImageSpec config;
  config.format = OIIO::TypeDesc::FLOAT;
  config.tile_width = config.tile_height = 64;
  config.attribute("wrapmodes", "periodic,periodic");
  // A hidden temporary name with no image extension (globs for images never
  // see it), so the writer's format is named explicitly.
  config.attribute("maketx:fileformatname", "openexr");
  std::filesystem::path temporary = temporaryPathFor(target);
  if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, rgb, temporary.string(),
                                        config)) {
    std::error_code ec;
    std::filesystem::remove(temporary, ec);
    throw failure(file, "cannot write its texture cache " + temporary.string() + ": " + OIIO::geterror());
  }
  std::error_code ec;
  std::filesystem::rename(temporary, target, ec);
  if (ec) throw failure(file, "cannot rename " + temporary.string() + ": " + ec.message());
  return srgb;
}

OIIO::TextureSystem* sharedTextureSystem() {
  static OIIO::TextureSystem* ts = [] {
    OIIO::TextureSystem* t = OIIO::TextureSystem::create(true);
    t->attribute("automip", 0);  // the cache files are MIP-mapped already
    return t;
  }();
  return ts;
}

}  // namespace

struct RgbTexture::Lookup {
  OIIO::TextureSystem* system = nullptr;
  OIIO::TextureSystem::TextureHandle* handle = nullptr;
  OIIO::TextureOpt options;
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
  std::string ext = file.extension().string();
  std::unique_ptr<OIIO::ImageInput> probe = ext.size() > 1 ? OIIO::ImageInput::create(ext.substr(1)) : nullptr;
  OIIO::ImageSpec opened;
  if (!probe) throw failure(file, "cannot read the image: no image reader for the extension '" + ext + "'");
  if (!probe->open(file.string(), opened)) {
    std::string why = probe->geterror();
    throw failure(file, "cannot read the image: " + (why.empty() ? "not a readable " + ext + " image" : why));
  }
  t->decodedFromSrgb_ = isIntegerFormat(probe->spec().format);
  try {
    requireImageSize(file, probe->spec().width, probe->spec().height, probe->spec().nchannels, kMaxTextureValues);
    // A decoded image depends on the config that decoded it: another $OCIO,
    // or an edited config, is another cache file.
    if (t->decodedFromSrgb_)
      hash = fnv1a64(hashHex(hashInputFile(ocioConfigPath(), "OpenColorIO config", kMaxJsonBytes)), hash);
  } catch (const InputError& e) {
    throw failure(file, e.what());
  }
  probe->close();
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.exr", static_cast<unsigned long long>(hash));
  t->cacheFile_ = cacheFolder() / name;
  if (!std::filesystem::is_regular_file(t->cacheFile_, ec)) convert(file, t->cacheFile_);

  auto lookup = std::make_unique<Lookup>();
  lookup->system = sharedTextureSystem();
  lookup->handle = lookup->system->get_texture_handle(OIIO::ustring(t->cacheFile_.string()));
  int resolution[2] = {0, 0};
  if (!lookup->handle || !lookup->system->good(lookup->handle) ||
      !lookup->system->get_texture_info(lookup->handle, nullptr, 0, OIIO::ustring("resolution"),
                                        OIIO::TypeDesc(OIIO::TypeDesc::INT, 2), resolution))
    throw failure(file, "the texture system cannot open " + t->cacheFile_.string() + ": " +
                            lookup->system->geterror());
  t->width_ = resolution[0];
  t->height_ = resolution[1];
  OIIO::TextureOpt& o = lookup->options;
  o.firstchannel = 0;
  o.interpmode = OIIO::TextureOpt::InterpBilinear;
  o.mipmode = OIIO::TextureOpt::MipModeNoMIP;  // the finest level
  o.swrap = o.twrap = OIIO::TextureOpt::WrapPeriodic;
  o.fill = 0.0f;
  t->lookup_ = std::move(lookup);
  return t;
}

Vec3 RgbTexture::rgb(Vec2 uv) const {
  // One TextureSystem (the shared one), so one info pointer per thread.
  thread_local OIIO::TextureSystem::Perthread* perThread = nullptr;
  if (!perThread) perThread = lookup_->system->get_perthread_info();
  OIIO::TextureOpt options = lookup_->options;  // texture() takes it by non-const reference
  float out[3] = {0.0f, 0.0f, 0.0f};
  // OIIO's t runs down the image from its first row; uv's v runs up.
  if (!lookup_->system->texture(lookup_->handle, perThread, options, uv.x, 1.0f - uv.y, 0.0f, 0.0f,
                                0.0f, 0.0f, 3, out))
    return Vec3(0.0f);
  return Vec3(out[0], out[1], out[2]);
}

}  // namespace phosphor
