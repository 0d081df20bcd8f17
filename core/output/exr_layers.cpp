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
  // The scene-linear conversion is linear, so it applies to absolute values
  // (and to each light group's, which then add up to the beauty's).
  OCIO::ConstCPUProcessorRcPtr toRgb =
      color.config->getProcessor(color.xyz.c_str(), color.rgb.name.c_str())->getDefaultCPUProcessor();
  auto rgbOf = [&](int x, int y, int z) {
    std::vector<float> rgb(3 * n);
    for (std::size_t p = 0; p < n; ++p) {
      rgb[3 * p] = mean[p * nc + x];
      rgb[3 * p + 1] = mean[p * nc + y];
      rgb[3 * p + 2] = mean[p * nc + z];
    }
    std::vector<float> xyz = rgb;
    OCIO::PackedImageDesc desc(rgb.data(), window.width(), window.height(), 3);
    toRgb->apply(desc);
    for (float& v : rgb)
      if (!std::isfinite(v)) v = 0.0f;
    return std::pair{rgb, xyz};
  };
  const auto [rgb, xyz] = rgbOf(cx, cy, cz);
  img.chromaticities = std::vector<float>(color.rgb.chromaticities.begin(), color.rgb.chromaticities.end());
  const std::filesystem::path config = std::filesystem::absolute(color.path).lexically_normal();
  img.metadata = {{"phosphor:colorspace", color.rgb.name},
                  {"phosphor:ocioConfig", config.string()}};
  if (color.rgb.acesContainer) {
    // SMPTE ST 2065-4 allows R, G, B (and A) only: the XYZ layers, the
    // sensor's other channels and the light groups stay out of an ACES container.
    img.acesContainer = true;
    img.channels = {"R", "G", "B"};
    img.pixels = rgb;
    return img;
  }

  // Each output channel is a plane of n values: the beauty's, then each
  // light group's (group.<name>.R/G/B, group.<name>.XYZ.X/Y/Z, then its
  // extra channels), then the sample count.
  std::vector<const float*> planes;  // per output channel: its first value ...
  std::vector<std::size_t> strides;  // ... and the step between pixels
  auto addPlanes = [&](const std::string& prefix, const std::vector<float>& rgbValues,
                       const std::vector<float>& xyzValues) {
    const char* rgbNames[] = {"R", "G", "B"};
    const char* xyzNames[] = {"XYZ.X", "XYZ.Y", "XYZ.Z"};
    for (int c = 0; c < 3; ++c) {
      img.channels.push_back(prefix + rgbNames[c]);
      planes.push_back(rgbValues.data() + c);
      strides.push_back(3);
    }
    for (int c = 0; c < 3; ++c) {
      img.channels.push_back(prefix + xyzNames[c]);
      planes.push_back(xyzValues.data() + c);
      strides.push_back(3);
    }
  };
  // No lone "Y" beside R, G, B: OpenEXR's RgbaInputFile (exr2aces,
  // exrmakepreview, every tool built on it) then reads the file as a
  // luminance image. Luminance is the XYZ layer's Y.
  addPlanes("", rgb, xyz);
  auto isGroupChannel = [](const std::string& c) { return c.rfind(kLightGroupPrefix, 0) == 0; };
  for (std::size_t c = 0; c < nc; ++c)  // the sensor's other channels (alpha-opic, scotopic, ...), by name
    if (int(c) != cx && int(c) != cy && int(c) != cz && !isGroupChannel(film.channels()[c])) {
      img.channels.push_back(film.channels()[c]);
      planes.push_back(mean.data() + c);
      strides.push_back(nc);
    }
  std::vector<std::vector<float>> groupPlanes;  // kept alive until the pixels are written
  groupPlanes.reserve(2 * lightGroupsOf(film).size());
  for (const std::string& g : lightGroupsOf(film)) {
    const std::string prefix = kLightGroupPrefix + g + ".";
    int gx = channel(film, (prefix + "X").c_str()), gy = channel(film, (prefix + "Y").c_str()),
        gz = channel(film, (prefix + "Z").c_str());
    if (gx < 0 || gy < 0 || gz < 0) throw std::logic_error("light group " + g + " has no X, Y, Z channels");
    auto [groupRgb, groupXyz] = rgbOf(gx, gy, gz);
    groupPlanes.push_back(std::move(groupRgb));
    groupPlanes.push_back(std::move(groupXyz));
    addPlanes(prefix, groupPlanes[groupPlanes.size() - 2], groupPlanes.back());
    for (std::size_t c = 0; c < nc; ++c) {
      const std::string& name = film.channels()[c];
      if (int(c) != gx && int(c) != gy && int(c) != gz && name.rfind(prefix, 0) == 0) {
        img.channels.push_back(name);
        planes.push_back(mean.data() + c);
        strides.push_back(nc);
      }
    }
  }
  // An interrupted render's pixels have n or n + 1 samples: keep each
  // pixel's count, so that --resume continues every pixel where it stopped.
  const bool counts = film.minCount() != film.maxCount();
  if (counts) img.channels.push_back(kSampleCountChannel);
  std::size_t out = img.channels.size();
  img.pixels.resize(out * n);
  for (std::size_t p = 0; p < n; ++p) {
    float* px = &img.pixels[out * p];
    for (std::size_t c = 0; c < planes.size(); ++c) px[c] = planes[c][p * strides[c]];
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

std::vector<std::string> lightGroupsOf(const Film& film) {
  std::vector<std::string> groups;
  const std::string prefix = kLightGroupPrefix;
  for (const std::string& c : film.channels()) {
    if (c.rfind(prefix, 0) != 0) continue;
    std::size_t dot = c.find('.', prefix.size());
    std::string g = c.substr(prefix.size(), dot == std::string::npos ? std::string::npos : dot - prefix.size());
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  }
  return groups;
}

std::string exrChannelOf(const Film& film, const std::string& c) {
  const auto& ch = film.channels();
  bool cie = std::find(ch.begin(), ch.end(), "X") != ch.end() && std::find(ch.begin(), ch.end(), "Y") != ch.end() &&
             std::find(ch.begin(), ch.end(), "Z") != ch.end();
  if (cie && (c == "X" || c == "Y" || c == "Z")) return "XYZ." + c;
  // A light group's X, Y, Z: group.<name>.XYZ.X and so on.
  const std::string prefix = kLightGroupPrefix;
  if (cie && c.rfind(prefix, 0) == 0) {
    std::size_t dot = c.find('.', prefix.size());
    if (dot != std::string::npos) {
      std::string rest = c.substr(dot + 1);
      if (rest == "X" || rest == "Y" || rest == "Z") return c.substr(0, dot + 1) + "XYZ." + rest;
    }
  }
  return c;
}

}  // namespace phosphor
