#include "exr_layers.h"

#include <OpenColorIO/OpenColorIO.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/output/exr_rgb_space.h"
#include "core/output/ocio_roles.h"
#include "spectral/text.h"

namespace OCIO = OCIO_NAMESPACE;

namespace phosphor {
namespace {

struct ExrColor : OutputConfig {
  ExrRgbSpace rgb;
};

ExrColor loadColor(const ExrColorOptions& o) {
  ExrColor c{loadOutputConfig(o.config), {}};
  c.rgb = describeExrRgbSpace(c.config, c.path, o.colorspace ? *o.colorspace : sceneLinearSpace(c.config, c.path), c.xyz);
  return c;
}

int channel(const Film& f, const char* name) {
  auto it = std::find(f.channels().begin(), f.channels().end(), name);
  return it == f.channels().end() ? -1 : int(it - f.channels().begin());
}

}  // namespace

void validateExrColorOptions(const ExrColorOptions& o) { loadColor(o); }

ExrImage exrImageFromFilm(const Film& film, const ExrColorOptions& o) {
  ExrImage img;
  img.width = film.width();
  img.height = film.height();
  const PixelWindow window = film.window();
  if (!film.holdsWholeImage()) img.crop = window;
  std::vector<float> mean = film.meanImage();
  int cx = channel(film, "X"), cy = channel(film, "Y"), cz = channel(film, "Z");
  if (cx < 0 || cy < 0 || cz < 0) {
    img.channels = film.channels();
    img.pixels = std::move(mean);
    return img;
  }
  const ExrColor color = loadColor(o);
  std::size_t n = window.pixels(), nc = film.channelCount();
  std::vector<float> rgb(3 * n);
  for (std::size_t p = 0; p < n; ++p) {
    rgb[3 * p] = mean[p * nc + cx];
    rgb[3 * p + 1] = mean[p * nc + cy];
    rgb[3 * p + 2] = mean[p * nc + cz];
  }
  std::vector<float> xyz = rgb;
  // The scene-linear conversion is linear, so it applies to absolute values.
  OCIO::ConstCPUProcessorRcPtr toRgb =
      color.config->getProcessor(color.xyz.c_str(), color.rgb.name.c_str())->getDefaultCPUProcessor();
  OCIO::PackedImageDesc desc(rgb.data(), window.width(), window.height(), 3);
  toRgb->apply(desc);
  img.chromaticities = std::vector<float>(color.rgb.chromaticities.begin(), color.rgb.chromaticities.end());
  const std::filesystem::path config = std::filesystem::absolute(color.path).lexically_normal();
  img.metadata = {{"oiio:ColorSpace", color.rgb.name}, {"phosphor:colorspace", color.rgb.name},
                  {"phosphor:ocioConfig", config.string()}};
  if (color.rgb.acesContainer) {
    // SMPTE ST 2065-4 allows R, G, B (and A) only: the XYZ layers and the
    // sensor's other channels stay out of an ACES container.
    img.acesContainer = true;
    img.channels = {"R", "G", "B"};
    img.pixels.resize(3 * n);
    for (std::size_t i = 0; i < 3 * n; ++i) img.pixels[i] = std::isfinite(rgb[i]) ? rgb[i] : 0.0f;
    return img;
  }

  // No lone "Y" beside R, G, B: OpenEXR's RgbaInputFile (exr2aces,
  // exrmakepreview, every tool built on it) then reads the file as a
  // luminance image. Luminance is the XYZ layer's Y.
  img.channels = {"R", "G", "B", "XYZ.X", "XYZ.Y", "XYZ.Z"};
  std::vector<int> extra;  // the sensor's other channels (alpha-opic, scotopic, ...), by name
  for (std::size_t c = 0; c < nc; ++c)
    if (int(c) != cx && int(c) != cy && int(c) != cz) {
      extra.push_back(int(c));
      img.channels.push_back(film.channels()[c]);
    }
  // An interrupted render's pixels have n or n + 1 samples: keep each
  // pixel's count, so that --resume continues every pixel where it stopped.
  const bool counts = film.minCount() != film.maxCount();
  if (counts) img.channels.push_back(kSampleCountChannel);
  std::size_t out = img.channels.size();
  img.pixels.resize(out * n);
  for (std::size_t p = 0; p < n; ++p) {
    float* px = &img.pixels[out * p];
    for (int c = 0; c < 3; ++c) px[c] = std::isfinite(rgb[3 * p + c]) ? rgb[3 * p + c] : 0.0f;
    for (int c = 0; c < 3; ++c) px[3 + c] = xyz[3 * p + c];
    for (std::size_t e = 0; e < extra.size(); ++e) px[6 + e] = mean[p * nc + extra[e]];
    if (counts) {
      const std::size_t w = std::size_t(window.width());
      px[out - 1] = float(film.count(window.x0 + int(p % w), window.y0 + int(p / w)));
    }
  }
  for (const std::string& c : img.channels)
    if (c.rfind("S0.", 0) == 0) {
      // Fichet, Pacanowski and Wilkie 2021: the layout's version and units.
      img.metadata.push_back({"spectralLayoutVersion", "1.0"});
      img.metadata.push_back({"emissiveUnits", "W.m^-2.sr^-1"});
      break;
    }
  return img;
}

std::string exrChannelOf(const Film& film, const std::string& c) {
  const auto& ch = film.channels();
  bool cie = std::find(ch.begin(), ch.end(), "X") != ch.end() && std::find(ch.begin(), ch.end(), "Y") != ch.end() &&
             std::find(ch.begin(), ch.end(), "Z") != ch.end();
  if (cie && (c == "X" || c == "Y" || c == "Z")) return "XYZ." + c;
  return c;
}

}  // namespace phosphor
