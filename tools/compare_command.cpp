#include "compare_command.h"

#include <OpenImageIO/imageio.h>
#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace phosphor {
namespace {

struct Image {
  std::string path;
  int width = 0, height = 0;
  std::vector<std::string> channels;
  std::vector<float> pixels;  // interleaved
};

Image readImage(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error(path + ": cannot open the image: " + OIIO::geterror());
  Image img;
  img.path = path;
  const OIIO::ImageSpec& spec = in->spec();
  img.width = spec.width;
  img.height = spec.height;
  img.channels = spec.channelnames;
  img.pixels.resize(std::size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.pixels.data()))
    throw std::runtime_error(path + ": cannot read the pixels: " + in->geterror());
  return img;
}

int channelIndex(const Image& img, const std::string& name) {
  auto it = std::find(img.channels.begin(), img.channels.end(), name);
  return it == img.channels.end() ? -1 : int(it - img.channels.begin());
}

struct Metrics {
  double relMse = 0, mse = 0, smape = 0, mape = 0;
  long nonFinite = 0;
};

Metrics metrics(const Image& a, const Image& r, int ca, int cr) {
  Metrics m;
  std::size_t n = std::size_t(a.width) * a.height, na = a.channels.size(), nr = r.channels.size();
  for (std::size_t p = 0; p < n; ++p) {
    double i = a.pixels[p * na + ca], ref = r.pixels[p * nr + cr];
    if (!std::isfinite(i) || !std::isfinite(ref)) {
      ++m.nonFinite;
      continue;
    }
    double d = i - ref;
    m.relMse += d * d / (ref * ref + 0.01);
    m.mse += d * d;
    m.smape += std::abs(d) / (std::abs(i) + std::abs(ref) + 0.01);
    m.mape += std::abs(d) / (std::abs(ref) + 0.01);
  }
  double count = double(n - m.nonFinite);
  if (count > 0) m.relMse /= count, m.mse /= count, m.smape /= count, m.mape /= count;
  return m;
}

}  // namespace

int runCompare(const std::string& imagePath, const std::string& referencePath, const std::string& channel,
               bool json) {
  Image image = readImage(imagePath), reference = readImage(referencePath);
  if (image.width != reference.width || image.height != reference.height)
    throw std::runtime_error(fmt::format("{} is {}x{} but {} is {}x{}", imagePath, image.width, image.height,
                                         referencePath, reference.width, reference.height));
  std::vector<std::string> shared;
  for (const std::string& c : image.channels)
    if (channelIndex(reference, c) >= 0) shared.push_back(c);
  if (shared.empty()) throw std::runtime_error(imagePath + " and " + referencePath + " share no channel");
  if (channelIndex(image, channel) < 0 || channelIndex(reference, channel) < 0)
    throw std::runtime_error("channel '" + channel + "' is not in both images (shared: " +
                             fmt::format("{}", fmt::join(shared, ", ")) + ")");

  Metrics lum = metrics(image, reference, channelIndex(image, channel), channelIndex(reference, channel));
  if (json) fmt::print("{{\n  \"image\": \"{}\",\n  \"reference\": \"{}\",\n  \"channels\": {{\n", imagePath, referencePath);
  else fmt::print("{:<10} {:>12} {:>12} {:>10} {:>10} {:>10}\n", "channel", "relMSE", "MSE", "SMAPE", "MAPE", "nonfinite");
  for (std::size_t k = 0; k < shared.size(); ++k) {
    Metrics m = metrics(image, reference, channelIndex(image, shared[k]), channelIndex(reference, shared[k]));
    if (json)
      fmt::print("    \"{}\": {{\"relMSE\": {:.9g}, \"MSE\": {:.9g}, \"SMAPE\": {:.9g}, \"MAPE\": {:.9g}, \"nonFinite\": {}}}{}\n",
                 shared[k], m.relMse, m.mse, m.smape, m.mape, m.nonFinite, k + 1 < shared.size() ? "," : "");
    else
      fmt::print("{:<10} {:>12.6g} {:>12.6g} {:>10.5f} {:>10.5f} {:>10}\n", shared[k], m.relMse, m.mse, m.smape,
                 m.mape, m.nonFinite);
  }
  if (json)
    fmt::print("  }},\n  \"luminance\": {{\"channel\": \"{}\", \"relMSE\": {:.9g}, \"MSE\": {:.9g}, \"SMAPE\": {:.9g}, "
               "\"MAPE\": {:.9g}, \"nonFinite\": {}}}\n}}\n",
               channel, lum.relMse, lum.mse, lum.smape, lum.mape, lum.nonFinite);
  return 0;
}

}  // namespace phosphor
