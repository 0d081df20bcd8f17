// libphosphor_oiio.so: the OpenImageIO side of image_library.h. Built as a
// module that only dlopen loads, so nothing links OpenImageIO but this.

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

#include <stdexcept>

#include "core/render/shared/image_library.h"

namespace phosphor {
namespace {

bool isIntegerFormat(OIIO::TypeDesc t) {
  switch (t.basetype) {
    case OIIO::TypeDesc::HALF:
    case OIIO::TypeDesc::FLOAT:
    case OIIO::TypeDesc::DOUBLE: return false;
    default: return true;
  }
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

OIIO::TextureSystem* sharedTextureSystem() {
  static OIIO::TextureSystem* ts = [] {
    OIIO::TextureSystem* t = OIIO::TextureSystem::create(true);
    t->attribute("automip", 0);  // the cache files are MIP-mapped already
    return t;
  }();
  return ts;
}

class OiioTexture final : public TextureSampler {
 public:
  explicit OiioTexture(const std::filesystem::path& file) : system_(sharedTextureSystem()) {
    handle_ = system_->get_texture_handle(OIIO::ustring(file.string()));
    int resolution[2] = {0, 0};
    if (!handle_ || !system_->good(handle_) ||
        !system_->get_texture_info(handle_, nullptr, 0, OIIO::ustring("resolution"),
                                   OIIO::TypeDesc(OIIO::TypeDesc::INT, 2), resolution))
      throw std::runtime_error("the texture system cannot open " + file.string() + ": " + oneLine(system_->geterror()));
    width_ = resolution[0];
    height_ = resolution[1];
    options_.firstchannel = 0;
    options_.interpmode = OIIO::TextureOpt::InterpBilinear;
    options_.mipmode = OIIO::TextureOpt::MipModeNoMIP;  // the finest level
    options_.swrap = options_.twrap = OIIO::TextureOpt::WrapPeriodic;
    options_.fill = 0.0f;
  }
  int width() const override { return width_; }
  int height() const override { return height_; }
  bool lookup(float s, float t, float out[3]) const override {
    // One TextureSystem (the shared one), so one info pointer per thread.
    thread_local OIIO::TextureSystem::Perthread* perThread = nullptr;
    if (!perThread) perThread = system_->get_perthread_info();
    OIIO::TextureOpt options = options_;  // texture() takes it by non-const reference
    return system_->texture(handle_, perThread, options, s, t, 0.0f, 0.0f, 0.0f, 0.0f, 3, out);
  }

 private:
  OIIO::TextureSystem* system_;
  OIIO::TextureSystem::TextureHandle* handle_ = nullptr;
  OIIO::TextureOpt options_;
  int width_ = 0, height_ = 0;
};

OIIO::ImageBufAlgo::TextAlignX alignOf(TextAlignX a) {
  return a == TextAlignX::Center ? OIIO::ImageBufAlgo::TextAlignX::Center : OIIO::ImageBufAlgo::TextAlignX::Left;
}

OIIO::ImageBufAlgo::TextAlignY alignOf(TextAlignY a) {
  return a == TextAlignY::Center ? OIIO::ImageBufAlgo::TextAlignY::Center : OIIO::ImageBufAlgo::TextAlignY::Baseline;
}

class OiioLibrary final : public ImageLibrary {
 public:
  ImageProbe probe(const std::filesystem::path& file) const override {
    std::string ext = file.extension().string();
    std::unique_ptr<OIIO::ImageInput> in = ext.size() > 1 ? OIIO::ImageInput::create(ext.substr(1)) : nullptr;
    if (!in) throw std::runtime_error("no image reader for the extension '" + ext + "'");
    OIIO::ImageSpec opened;
    if (!in->open(file.string(), opened)) {
      std::string why = oneLine(in->geterror());
      throw std::runtime_error(why.empty() ? "not a readable " + ext + " image" : why);
    }
    const OIIO::ImageSpec& s = in->spec();
    return {s.width, s.height, s.nchannels, isIntegerFormat(s.format)};
  }

  DecodedImage read(const std::filesystem::path& file) const override {
    OIIO::ImageSpec readConfig;
    readConfig.attribute("oiio:UnassociatedAlpha", 1);  // colour as stored, not premultiplied
    OIIO::ImageBuf source(file.string(), 0, 0, nullptr, &readConfig);
    if (!source.read(0, 0, true, OIIO::TypeDesc::FLOAT)) throw std::runtime_error(oneLine(source.geterror()));
    const OIIO::ImageSpec& native = source.nativespec();
    if (native.width <= 0 || native.height <= 0 || native.nchannels <= 0 || native.depth > 1)
      throw std::runtime_error("not a 2D image");
    const bool grey = native.nchannels < 3;
    const int order[3] = {0, grey ? 0 : 1, grey ? 0 : 2};
    OIIO::ImageBuf rgb;
    if (!OIIO::ImageBufAlgo::channels(rgb, source, 3, order))
      throw std::runtime_error("cannot select its channels: " + oneLine(rgb.geterror()));
    DecodedImage out{native.width, native.height, native.nchannels, isIntegerFormat(native.format), {}};
    out.rgb.resize(std::size_t(out.width) * std::size_t(out.height) * 3);
    rgb.get_pixels(rgb.roi(), OIIO::TypeDesc::FLOAT, out.rgb.data());
    return out;
  }

  void writeTexture(const DecodedImage& linear, const std::filesystem::path& target) const override {
    OIIO::ImageBuf rgb(OIIO::ImageSpec(linear.width, linear.height, 3, OIIO::TypeDesc::FLOAT));
    rgb.set_pixels(rgb.roi(), OIIO::TypeDesc::FLOAT, linear.rgb.data());
    OIIO::ImageSpec config;
    config.format = OIIO::TypeDesc::FLOAT;
    config.tile_width = config.tile_height = 64;
    config.attribute("wrapmodes", "periodic,periodic");
    // The target may be a hidden temporary name with no image extension.
    config.attribute("maketx:fileformatname", "openexr");
    if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, rgb, target.string(), config))
      throw std::runtime_error(oneLine(OIIO::geterror()));
  }

  std::unique_ptr<TextureSampler> openTexture(const std::filesystem::path& tiled) const override {
    return std::make_unique<OiioTexture>(tiled);
  }

  std::vector<float> colorMap(const std::vector<float>& positions, const std::string& map) const override {
    const int n = int(positions.size());
    OIIO::ImageBuf t(OIIO::ImageSpec(n, 1, 1, OIIO::TypeDesc::FLOAT));
    t.set_pixels(t.roi(), OIIO::TypeDesc::FLOAT, positions.data());
    OIIO::ImageBuf rgb = OIIO::ImageBufAlgo::color_map(t, 0, map);
    if (rgb.has_error()) throw std::runtime_error("false colour map '" + map + "': " + oneLine(rgb.geterror()));
    std::vector<float> out(positions.size() * 3);
    rgb.get_pixels(rgb.roi(), OIIO::TypeDesc::FLOAT, out.data());
    return out;
  }

  std::optional<TextBox> textSize(const std::string& text, int size, const char* font) const override {
    OIIO::ROI box = OIIO::ImageBufAlgo::text_size(text, size, font);
    if (!box.defined()) return std::nullopt;
    return TextBox{box.width(), box.height()};
  }

  bool drawText(RgbCanvas& canvas, int x, int y, const std::string& text, int size, const char* font,
                const float colour[3], TextAlignX alignX, TextAlignY alignY) const override {
    // An ImageBuf over the canvas's own memory: the text is drawn in place.
    OIIO::ImageBuf view(OIIO::ImageSpec(canvas.width, canvas.height, 3, OIIO::TypeDesc::FLOAT), canvas.rgb.data());
    return OIIO::ImageBufAlgo::render_text(view, x, y, text, size, font, {colour, 3}, alignOf(alignX), alignOf(alignY));
  }
};

}  // namespace
}  // namespace phosphor

extern "C" const phosphor::ImageLibrary* phosphorImageLibrary() {
  static const phosphor::OiioLibrary library;
  return &library;
}
