#include "core/output/exr_file.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfChromaticitiesAttribute.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <Imath/half.h>
#include <fmt/core.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>

namespace phosphor {
namespace {

// OpenEXR compresses and decompresses blocks of scanlines in parallel on
// its own thread pool; zip compression is a sizeable part of a short render.
void useAllCores() {
  static std::once_flag once;
  std::call_once(once, [] { Imf::setGlobalThreadCount(int(std::max(1u, std::thread::hardware_concurrency()))); });
}

// The attributes OpenEXR itself sets from the windows, channels and options.
bool isStructural(const std::string& name) {
  for (const char* s : {"channels", "compression", "dataWindow", "displayWindow", "lineOrder", "pixelAspectRatio",
                        "screenWindowCenter", "screenWindowWidth", "tiles", "type", "name", "version", "chunkCount",
                        "chromaticities"})
    if (name == s) return true;
  return false;
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

std::optional<MetadataValue> valueOf(const Imf::Attribute& a) {
  if (auto* s = dynamic_cast<const Imf::StringAttribute*>(&a)) return s->value();
  if (auto* i = dynamic_cast<const Imf::IntAttribute*>(&a)) return i->value();
  if (auto* f = dynamic_cast<const Imf::FloatAttribute*>(&a)) return f->value();
  if (auto* d = dynamic_cast<const Imf::DoubleAttribute*>(&a)) return d->value();
  if (auto* m = dynamic_cast<const Imf::M44fAttribute*>(&a)) {
    Matrix44 out;
    for (int i = 0; i < 16; ++i) out[std::size_t(i)] = m->value()[i / 4][i % 4];
    return out;
  }
  return std::nullopt;
}

void insert(Imf::Header& h, const std::string& key, const MetadataValue& value) {
  struct Insert {
    Imf::Header& h;
    const std::string& key;
    void operator()(const std::string& s) const { h.insert(key, Imf::StringAttribute(s)); }
    void operator()(int v) const { h.insert(key, Imf::IntAttribute(v)); }
    void operator()(float v) const { h.insert(key, Imf::FloatAttribute(v)); }
    void operator()(double v) const { h.insert(key, Imf::DoubleAttribute(v)); }
    void operator()(const Matrix44& m) const {
      Imath::M44f out;
      for (int i = 0; i < 16; ++i) out[i / 4][i % 4] = m[std::size_t(i)];
      h.insert(key, Imf::M44fAttribute(out));
    }
  };
  std::visit(Insert{h, key}, value);
}

constexpr std::pair<const char*, Imf::Compression> kCompressions[] = {
    {"none", Imf::NO_COMPRESSION},   {"rle", Imf::RLE_COMPRESSION},   {"zips", Imf::ZIPS_COMPRESSION},
    {"zip", Imf::ZIP_COMPRESSION},   {"piz", Imf::PIZ_COMPRESSION},   {"pxr24", Imf::PXR24_COMPRESSION},
    {"b44", Imf::B44_COMPRESSION},   {"b44a", Imf::B44A_COMPRESSION}, {"dwaa", Imf::DWAA_COMPRESSION},
    {"dwab", Imf::DWAB_COMPRESSION}};

Imf::Compression compressionOf(const std::string& name) {
  for (const auto& [n, c] : kCompressions)
    if (name == n) return c;
  throw std::logic_error("unknown EXR compression '" + name + "'");
}

std::string compressionName(Imf::Compression compression) {
  for (const auto& [n, c] : kCompressions)
    if (compression == c) return n;
  return "zip";  // a newer method: rewritten as zip
}

ExrHeader headerOf(const Imf::Header& h, const std::filesystem::path& path) {
  if (h.hasType() && (h.type() == Imf::DEEPSCANLINE || h.type() == Imf::DEEPTILE))
    throw std::runtime_error(path.string() + ": a deep EXR, not an image of one value per pixel");
  const Imath::Box2i& display = h.displayWindow();
  const Imath::Box2i& data = h.dataWindow();
  if (display.min.x != 0 || display.min.y != 0)
    throw std::runtime_error(fmt::format("{}: its display window starts at ({}, {}), not at pixel (0, 0)",
                                         path.string(), display.min.x, display.min.y));
  ExrHeader out;
  out.width = display.max.x + 1;
  out.height = display.max.y + 1;
  out.data = {data.min.x, data.min.y, data.max.x + 1, data.max.y + 1};
  if (out.data.x0 < 0 || out.data.y0 < 0 || out.data.x1 > out.width || out.data.y1 > out.height ||
      out.data.x0 >= out.data.x1 || out.data.y0 >= out.data.y1)
    throw std::runtime_error(fmt::format("{}: its data window [{}, {}, {}, {}] does not lie inside its {}x{} display window",
                                         path.string(), out.data.x0, out.data.y0, out.data.x1, out.data.y1, out.width,
                                         out.height));
  out.compression = compressionName(h.compression());
  for (auto c = h.channels().begin(); c != h.channels().end(); ++c) {
    if (c.channel().xSampling != 1 || c.channel().ySampling != 1)
      throw std::runtime_error(path.string() + ": channel " + c.name() + " is subsampled");
    out.channels.push_back(c.name());
    out.halfChannels.push_back(c.channel().type == Imf::HALF);
  }
  for (auto a = h.begin(); a != h.end(); ++a) {
    if (isStructural(a.name())) continue;
    if (std::optional<MetadataValue> v = valueOf(a.attribute())) out.attributes.emplace_back(a.name(), *v);
  }
  if (Imf::hasChromaticities(h)) {
    const Imf::Chromaticities& c = Imf::chromaticities(h);
    out.chromaticities = std::array<float, 8>{c.red.x, c.red.y, c.green.x, c.green.y, c.blue.x, c.blue.y,
                                              c.white.x, c.white.y};
  }
  return out;
}

}  // namespace

std::optional<MetadataValue> ExrHeader::find(const std::string& key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return v;
  return std::nullopt;
}

std::string ExrHeader::text(const std::string& key) const {
  std::optional<MetadataValue> v = find(key);
  return v ? metadataText(*v) : std::string();
}

void ExrHeader::set(const std::string& key, MetadataValue value) {
  for (auto& [k, v] : attributes)
    if (k == key) {
      v = std::move(value);
      return;
    }
  attributes.emplace_back(key, std::move(value));
}

int ExrHeader::channelIndex(const std::string& name) const {
  auto it = std::find(channels.begin(), channels.end(), name);
  return it == channels.end() ? -1 : int(it - channels.begin());
}

ExrHeader readExrHeader(const std::filesystem::path& path) {
  try {
    Imf::InputFile in(path.c_str());
    return headerOf(in.header(), path);
  } catch (const std::exception& e) {  // OpenEXR's Iex exceptions too
    if (std::string(e.what()).rfind(path.string() + ":", 0) == 0) throw;
    throw std::runtime_error(path.string() + ": cannot open the image: " + oneLine(e.what()));
  }
}

ExrPixels readExr(const std::filesystem::path& path) {
  useAllCores();
  ExrPixels out;
  try {
    Imf::InputFile in(path.c_str());
    out.header = headerOf(in.header(), path);
    const Imath::Box2i& window = in.header().dataWindow();
    const std::size_t nc = out.header.channels.size();
    out.pixels.assign(out.header.data.pixels() * nc, 0.0f);
    Imf::FrameBuffer frame;
    const std::size_t xStride = nc * sizeof(float), yStride = xStride * std::size_t(out.header.data.width());
    for (std::size_t c = 0; c < nc; ++c)
      frame.insert(out.header.channels[c], Imf::Slice::Make(Imf::FLOAT, out.pixels.data() + c, window, xStride, yStride));
    in.setFrameBuffer(frame);
    in.readPixels(window.min.y, window.max.y);
  } catch (const std::exception& e) {  // OpenEXR's Iex exceptions too
    if (std::string(e.what()).rfind(path.string() + ":", 0) == 0) throw;
    throw std::runtime_error(path.string() + ": cannot read the image: " + oneLine(e.what()));
  }
  return out;
}

void writeExrFile(const std::filesystem::path& path, const ExrHeader& header, const std::vector<float>& pixels) {
  const std::size_t nc = header.channels.size();
  if (pixels.size() != header.data.pixels() * nc || header.halfChannels.size() != nc)
    throw std::logic_error("the EXR's pixels do not fill its data window");
  useAllCores();
  const Imath::Box2i display({0, 0}, {header.width - 1, header.height - 1});
  const Imath::Box2i window({header.data.x0, header.data.y0}, {header.data.x1 - 1, header.data.y1 - 1});
  Imf::Header h(display, window);
  h.compression() = compressionOf(header.compression);
  // OpenEXR converts pixel types when reading but not when writing: half
  // channels are written from a half copy.
  std::vector<Imath::half> halves;
  if (std::find(header.halfChannels.begin(), header.halfChannels.end(), true) != header.halfChannels.end())
    halves.assign(pixels.begin(), pixels.end());
  Imf::FrameBuffer frame;
  const std::size_t width = std::size_t(header.data.width());
  for (std::size_t c = 0; c < nc; ++c) {
    const bool half = header.halfChannels[c];
    h.channels().insert(header.channels[c], Imf::Channel(half ? Imf::HALF : Imf::FLOAT));
    if (half)
      frame.insert(header.channels[c], Imf::Slice::Make(Imf::HALF, halves.data() + c, window, nc * sizeof(Imath::half),
                                                        nc * sizeof(Imath::half) * width));
    else
      frame.insert(header.channels[c], Imf::Slice::Make(Imf::FLOAT, pixels.data() + c, window, nc * sizeof(float),
                                                        nc * sizeof(float) * width));
  }
  for (const auto& [key, value] : header.attributes)
    if (!isStructural(key)) insert(h, key, value);
  if (header.chromaticities) {
    const auto& c = *header.chromaticities;
    Imf::addChromaticities(h, Imf::Chromaticities({c[0], c[1]}, {c[2], c[3]}, {c[4], c[5]}, {c[6], c[7]}));
  }
  try {
    Imf::OutputFile out(path.c_str(), h);
    out.setFrameBuffer(frame);
    out.writePixels(header.data.height());
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": cannot write the image: " + oneLine(e.what()));
  }
}

}  // namespace phosphor
