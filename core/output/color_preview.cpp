#include "color_preview.h"

#include <OpenColorIO/OpenColorIO.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/output/png_output.h"
#include "spectral/data_directory.h"
#include "core/render/shared/ocio_files.h"
#include "spectral/input_files.h"
#include "spectral/text.h"

namespace OCIO = OCIO_NAMESPACE;

namespace phosphor {
namespace {

void requireNames(const OCIO::ConstConfigRcPtr& config, const PreviewOptions& o, const std::filesystem::path& path) {
  std::vector<std::string> displays;
  for (int i = 0; i < config->getNumDisplays(); ++i) displays.emplace_back(config->getDisplay(i));
  if (std::find(displays.begin(), displays.end(), o.display) == displays.end())
    throw std::runtime_error(path.string() + ": no display '" + o.display + "' (displays: " + joinNames(displays) + ")");
  std::vector<std::string> views;
  for (int i = 0; i < config->getNumViews(o.display.c_str()); ++i) views.emplace_back(config->getView(o.display.c_str(), i));
  if (std::find(views.begin(), views.end(), o.view) == views.end())
    throw std::runtime_error(path.string() + ": display '" + o.display + "' has no view '" + o.view +
                             "' (views: " + joinNames(views) + ")");
  if (!config->getColorSpace("CIE-XYZ-D65"))
    throw std::runtime_error(path.string() + ": the config has no 'CIE-XYZ-D65' colour space, which the film holds");
}

int channel(const Film& film, const char* name) {
  const auto& c = film.channels();
  auto it = std::find(c.begin(), c.end(), name);
  if (it == c.end()) throw std::runtime_error("a preview needs the channels X, Y, Z (a CIE observer sensor)");
  return int(it - c.begin());
}

}  // namespace

void validatePreviewOptions(const PreviewOptions& o) {
  std::filesystem::path path = ocioConfigPath(o.config);
  requireNames(loadOcioConfig(path), o, path);
}

std::vector<float> previewPixels(const Film& film, const PreviewOptions& o) {
  std::filesystem::path path = ocioConfigPath(o.config);
  OCIO::ConstConfigRcPtr config = loadOcioConfig(path);
  requireNames(config, o, path);
  int cx = channel(film, "X"), cy = channel(film, "Y"), cz = channel(film, "Z");

  // The pixels rendered (a crop's window), and so their exposure: a PNG has
  // no display window to place them in (README "Output").
  const PixelWindow w = film.window();
  std::size_t n = w.pixels();
  std::vector<float> rgb(3 * n);
  double logSum = 0.0;
  for (int y = w.y0; y < w.y1; ++y)
    for (int x = w.x0; x < w.x1; ++x) {
      std::size_t p = std::size_t(y - w.y0) * w.width() + (x - w.x0);
      rgb[3 * p] = float(film.mean(x, y, cx));
      rgb[3 * p + 1] = float(film.mean(x, y, cy));
      rgb[3 * p + 2] = float(film.mean(x, y, cz));
      logSum += std::log(1e-6 + std::max(0.0, film.mean(x, y, cy)));
    }
  double scale = o.stops ? std::exp2(*o.stops) : 0.18 / std::exp(logSum / double(n));
  // The ACES view is not monotone far past white: there OCIO returns
  // near-black (issue 15: +20 stops darkened the preview instead).
  // Every display view is saturated long before kBrightest, so a pixel
  // brighter than that is scaled down to it, keeping its chromaticity.
  constexpr double kBrightest = 1e4;
  for (std::size_t p = 0; p < n; ++p) {
    float* v = &rgb[3 * p];
    double peak = std::max({double(v[0]), double(v[1]), double(v[2])}) * scale;
    double s = peak > kBrightest ? kBrightest / std::max({double(v[0]), double(v[1]), double(v[2])}) : scale;
    for (int c = 0; c < 3; ++c) v[c] = float(v[c] * s);
  }

  OCIO::DisplayViewTransformRcPtr t = OCIO::DisplayViewTransform::Create();
  t->setSrc("CIE-XYZ-D65");
  t->setDisplay(o.display.c_str());
  t->setView(o.view.c_str());
  try {
    OCIO::ConstCPUProcessorRcPtr cpu = config->getProcessor(t)->getDefaultCPUProcessor();
    OCIO::PackedImageDesc image(rgb.data(), w.width(), w.height(), 3);
    cpu->apply(image);
  } catch (const OCIO::Exception& e) {
    throw std::runtime_error(path.string() + ": OpenColorIO cannot build the view: " + e.what());
  }
  for (float& v : rgb) v = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
  return rgb;
}

void writePreviewPng(const std::filesystem::path& path, const Film& film, const PreviewOptions& o) {
  writePng8(path, film.window().width(), film.window().height(), previewPixels(film, o));
}

}  // namespace phosphor
