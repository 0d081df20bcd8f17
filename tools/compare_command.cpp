#include "compare_command.h"

#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "image_metrics.h"
#include "input_image.h"

namespace phosphor {
namespace {

// An image's pixels (its data window) and where they lie in the image.
struct WindowedImage {
  FloatImage pixels;
  ImageWindows windows;
};

WindowedImage readImage(const std::string& path) {
  ExrPixels read = readInputImage(path);
  WindowedImage img;
  img.windows = imageWindows(read.header);
  img.pixels.width = read.header.data.width();
  img.pixels.height = read.header.data.height();
  img.pixels.channels = std::move(read.header.channels);
  img.pixels.pixels = std::move(read.pixels);
  return img;
}

// The reference's pixels of the image's data window: a crop compares with
// the same pixels of a whole reference (or of a crop that holds it).
FloatImage referencePixelsOf(const WindowedImage& image, const WindowedImage& reference, const CompareOptions& o) {
  const ImageWindows &a = image.windows, &r = reference.windows;
  if (a.width != r.width || a.height != r.height)
    throw std::runtime_error(fmt::format("{} is {}x{} but {} is {}x{}", o.image, a.width, a.height, o.reference,
                                         r.width, r.height));
  if (a.data.x0 < r.data.x0 || a.data.y0 < r.data.y0 || a.data.x1 > r.data.x1 || a.data.y1 > r.data.y1)
    throw std::runtime_error(fmt::format("{} holds {} but the reference {} only {}", o.image, describeWindows(a),
                                         o.reference, describeWindows(r)));
  if (a.data == r.data) return reference.pixels;
  const FloatImage& full = reference.pixels;
  FloatImage cut{a.data.width(), a.data.height(), full.channels, {}};
  const std::size_t nc = full.channels.size();
  cut.pixels.reserve(cut.pixelCount() * nc);
  for (int y = a.data.y0; y < a.data.y1; ++y) {
    const float* row = &full.pixels[(std::size_t(y - r.data.y0) * full.width + (a.data.x0 - r.data.x0)) * nc];
    cut.pixels.insert(cut.pixels.end(), row, row + std::size_t(a.data.width()) * nc);
  }
  return cut;
}

std::vector<std::string> missingFrom(const FloatImage& img, const std::vector<std::string>& names) {
  std::vector<std::string> missing;
  for (const std::string& n : names)
    if (img.channel(n) < 0) missing.push_back(n);
  return missing;
}

void requireSameChannels(const FloatImage& a, const FloatImage& r, const CompareOptions& o) {
  std::vector<std::string> notInReference = missingFrom(r, a.channels), notInImage = missingFrom(a, r.channels);
  if (!notInReference.empty() || !notInImage.empty()) {
    std::string why;
    if (!notInReference.empty())
      why += fmt::format("{} has {} that {} lacks", o.image, fmt::join(notInReference, ", "), o.reference);
    if (!notInImage.empty())
      why += fmt::format("{}{} has {} that {} lacks", why.empty() ? "" : "; ", o.reference,
                         fmt::join(notInImage, ", "), o.image);
    throw std::runtime_error("the images have different channels: " + why);
  }
}

// The luminance channel: --channel, else the XYZ layer's Y (Phosphor's
// images), else a lone Y (older images, other renderers').
std::string luminanceChannel(const FloatImage& a, const CompareOptions& o) {
  std::string name = o.channel.value_or(a.channel("XYZ.Y") >= 0 ? "XYZ.Y" : "Y");
  if (a.channel(name) < 0)
    throw std::runtime_error(fmt::format("no channel '{}' to take as luminance (channels: {}){}", name,
                                         fmt::join(a.channels, ", "), o.channel ? "" : "; name one with --channel"));
  return name;
}

std::string jsonMetrics(const ChannelErrors& m) {
  return fmt::format("\"relMSE\": {:.9g}, \"MSE\": {:.9g}, \"SMAPE\": {:.9g}, \"MAPE\": {:.9g}, \"nonFinite\": {}",
                     m.relMse, m.mse, m.smape, m.mape, m.nonFinite);
}

}  // namespace

CLI::App* addCompareCommand(CLI::App& app, CompareOptions& o) {
  CLI::App* c = app.add_subcommand("compare", "Error metrics of an EXR against a reference EXR");
  c->add_option("image", o.image, "The image")->required();
  c->add_option("reference", o.reference, "The reference")->required();
  c->add_option("--channel", o.channel, "Luminance channel (default: XYZ.Y, else Y)");
  c->add_option("--white", o.whiteLuminance,
                "Luminance of CIELAB white for CIEDE2000 (default: the reference's 99th percentile)");
  c->add_flag("--json", o.json, "JSON instead of a table");
  return c;
}

int runCompare(const CompareOptions& o) {
  if (o.whiteLuminance && !(*o.whiteLuminance > 0.0 && std::isfinite(*o.whiteLuminance)))
    throw std::runtime_error("--white must be a positive luminance");
  const WindowedImage windowed = readImage(o.image);
  const FloatImage& image = windowed.pixels;
  const FloatImage reference = referencePixelsOf(windowed, readImage(o.reference), o);
  requireSameChannels(image, reference, o);

  auto errorsOf = [&](const std::string& name) {
    return channelErrors(image, image.channel(name), reference, reference.channel(name));
  };
  const std::string luminance = luminanceChannel(image, o);
  ChannelErrors lum = errorsOf(luminance);
  std::optional<ColourErrors> colour = colourErrors(image, reference, o.whiteLuminance);

  if (o.json) {
    const PixelWindow& w = windowed.windows.data;
    fmt::print("{{\n  \"image\": \"{}\",\n  \"reference\": \"{}\",\n  \"width\": {},\n  \"height\": {},\n",
               o.image, o.reference, image.width, image.height);
    fmt::print("  \"window\": [{}, {}, {}, {}],\n", w.x0, w.y0, w.x1, w.y1);
    fmt::print("  \"luminance\": {{\"channel\": \"{}\", {}}},\n", luminance, jsonMetrics(lum));
    if (colour)
      fmt::print("  \"CIEDE2000\": {{\"mean\": {:.9g}, \"whiteLuminance\": {:.9g}, \"nonFinite\": {}}},\n",
                 colour->meanDeltaE2000, colour->whiteLuminance, colour->nonFinite);
    else
      fmt::print("  \"CIEDE2000\": null,\n");
    fmt::print("  \"channels\": {{\n");
    for (std::size_t k = 0; k < image.channels.size(); ++k)
      fmt::print("    \"{}\": {{{}}}{}\n", image.channels[k], jsonMetrics(errorsOf(image.channels[k])),
                 k + 1 < image.channels.size() ? "," : "");
    fmt::print("  }}\n}}\n");
    return 0;
  }
  fmt::print("{:<16} {:>12} {:>12} {:>10} {:>10} {:>10}\n", "channel", "relMSE", "MSE", "SMAPE", "MAPE",
             "nonfinite");
  auto row = [](const std::string& name, const ChannelErrors& m) {
    fmt::print("{:<16} {:>12.6g} {:>12.6g} {:>10.5f} {:>10.5f} {:>10}\n", name, m.relMse, m.mse, m.smape, m.mape,
               m.nonFinite);
  };
  row("luminance (" + luminance + ")", lum);
  for (const std::string& c : image.channels) row(c, errorsOf(c));
  if (colour)
    fmt::print("mean CIEDE2000 {:.4f} (CIELAB against D65 white of Y = {:.6g}; {} non-finite pixels)\n",
               colour->meanDeltaE2000, colour->whiteLuminance, colour->nonFinite);
  else
    fmt::print("mean CIEDE2000: n/a (the images have no XYZ layers)\n");
  return 0;
}

}  // namespace phosphor
