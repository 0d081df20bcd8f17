#include "color_preview.h"

#include <OpenColorIO/OpenColorIO.h>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/output/ocio_roles.h"
#include "core/output/png_output.h"
#include "spectral/text.h"

namespace OCIO = OCIO_NAMESPACE;

namespace phosphor {
namespace {

struct LoadedPreview : OutputConfig {
  PreviewTransform transform;
};

LoadedPreview loadPreview(const PreviewOptions& o) {
  LoadedPreview l{loadOutputConfig(o.config), {}};
  const std::string& path = l.path.string();
  std::vector<std::string> displays;
  for (int i = 0; i < l.config->getNumDisplays(); ++i) displays.emplace_back(l.config->getDisplay(i));
  std::string display = o.display ? *o.display : defaultDisplay(l.config, l.path);
  if (std::find(displays.begin(), displays.end(), display) == displays.end())
    throw std::runtime_error(path + ": no display '" + display + "' (displays: " + joinNames(displays) + ")");
  std::vector<std::string> views;
  for (int i = 0; i < l.config->getNumViews(display.c_str()); ++i) views.emplace_back(l.config->getView(display.c_str(), i));
  std::string view = o.view ? *o.view : defaultView(l.config, l.path, display);
  if (std::find(views.begin(), views.end(), view) == views.end())
    throw std::runtime_error(path + ": display '" + display + "' has no view '" + view + "' (views: " +
                             joinNames(views) + ")");
  l.transform = {display, view};
  return l;
}

int channel(const Film& film, const char* name) {
  const auto& c = film.channels();
  auto it = std::find(c.begin(), c.end(), name);
  if (it == c.end()) throw std::runtime_error("a preview needs the channels X, Y, Z (a CIE observer sensor)");
  return int(it - c.begin());
}


// Whether the display's colour space is sRGB: its conversion from the
// display reference (CIE XYZ D65 in every OCIO 2 config) equals OCIO's
// built-in CIE-XYZ-D65 to sRGB on greys and primaries, to 1e-4.
bool isSrgbDisplay(const LoadedPreview& l) {
  try {
    const char* name = l.config->getDisplayViewColorSpaceName(l.transform.display.c_str(), l.transform.view.c_str());
    OCIO::ConstColorSpaceRcPtr cs = name ? l.config->getColorSpace(name) : nullptr;
    if (!cs || cs->getReferenceSpaceType() != OCIO::REFERENCE_SPACE_DISPLAY) return false;
    OCIO::ConstTransformRcPtr from = cs->getTransform(OCIO::COLORSPACE_DIR_FROM_REFERENCE);
    if (!from) return false;
    OCIO::BuiltinTransformRcPtr srgb = OCIO::BuiltinTransform::Create();
    srgb->setStyle("DISPLAY - CIE-XYZ-D65_to_sRGB");
    OCIO::ConstCPUProcessorRcPtr a = l.config->getProcessor(from)->getDefaultCPUProcessor();
    OCIO::ConstCPUProcessorRcPtr b = l.config->getProcessor(srgb)->getDefaultCPUProcessor();
    const float colours[5][3] = {{0.01f, 0.01f, 0.01f}, {0.2f, 0.21f, 0.23f}, {0.9505f, 1.0f, 1.089f},
                                 {0.41f, 0.21f, 0.02f}, {0.18f, 0.07f, 0.95f}};
    for (const auto& c : colours) {
      float u[3] = {c[0], c[1], c[2]}, v[3] = {c[0], c[1], c[2]};
      a->applyRGB(u);
      b->applyRGB(v);
      for (int k = 0; k < 3; ++k)
        if (!(std::abs(u[k] - v[k]) < 1e-4f)) return false;
    }
    return true;
  } catch (const OCIO::Exception&) {
    return false;
  }
}

}  // namespace

void validatePreviewOptions(const PreviewOptions& o) { loadPreview(o); }

PreviewTransform previewTransform(const PreviewOptions& o) { return loadPreview(o).transform; }

PreviewImage renderPreview(const Film& film, const PreviewOptions& o) {
  const LoadedPreview loaded = loadPreview(o);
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
  PreviewImage out;
  out.transform = loaded.transform;
  out.stops = std::log2(scale);
  out.automatic = !o.stops;
  out.srgb = isSrgbDisplay(loaded);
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
  t->setSrc(loaded.xyz.c_str());
  t->setDisplay(loaded.transform.display.c_str());
  t->setView(loaded.transform.view.c_str());
  try {
    OCIO::ConstCPUProcessorRcPtr cpu = loaded.config->getProcessor(t)->getDefaultCPUProcessor();
    OCIO::PackedImageDesc image(rgb.data(), w.width(), w.height(), 3);
    cpu->apply(image);
  } catch (const OCIO::Exception& e) {
    throw std::runtime_error(loaded.path.string() + ": OpenColorIO cannot build the view: " + e.what());
  }
  for (float& v : rgb) v = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
  out.rgb = std::move(rgb);
  return out;
}

std::vector<float> previewPixels(const Film& film, const PreviewOptions& o) { return renderPreview(film, o).rgb; }

void writePreviewPng(const std::filesystem::path& path, const PreviewImage& preview, int width, int height) {
  PngTags tags;
  tags.srgb = preview.srgb;
  tags.text = {{"phosphor_display", preview.transform.display},
               {"phosphor_view", preview.transform.view},
               {"phosphor_exposure_stops", fmt::format("{:.4f}", preview.stops)},
               {"phosphor_exposure", preview.automatic ? "automatic (log-average luminance to 0.18)" : "chosen"}};
  writePng8(path, width, height, preview.rgb, tags);
}

void writePreviewPng(const std::filesystem::path& path, const Film& film, const PreviewOptions& o) {
  writePreviewPng(path, renderPreview(film, o), film.window().width(), film.window().height());
}

}  // namespace phosphor
