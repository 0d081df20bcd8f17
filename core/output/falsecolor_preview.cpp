#include "falsecolor_preview.h"

#include <OpenColorIO/OpenColorIO.h>
#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "core/output/grid_overlay.h"
#include "core/output/png_output.h"
#include "core/render/shared/image_library.h"
#include "spectral/text.h"

namespace OCIO = OCIO_NAMESPACE;

namespace phosphor {
namespace {

constexpr std::array<const char*, 5> kMaps = {"turbo", "viridis", "inferno", "magma", "plasma"};
constexpr double kMaxDecades = 6.0;
constexpr const char* kFont = "DejaVuSans";  // fonts-dejavu-core; OpenImageIO searches /usr/share/fonts

std::string mapNames() { return joinNames(kMaps); }

int luminanceChannel(const Film& film) {
  const auto& c = film.channels();
  auto it = std::find(c.begin(), c.end(), "Y");
  if (it == c.end()) throw std::runtime_error("a false-colour preview needs the luminance channel Y (a CIE observer sensor)");
  return int(it - c.begin());
}

// Position of a luminance on the log scale, in [0, 1]; NaN stays NaN.
float scalePosition(double cdPerM2, const LuminanceRange& r) {
  if (std::isnan(cdPerM2)) return NAN;
  if (!(cdPerM2 > r.lo)) return 0.0f;
  double t = std::log10(cdPerM2 / r.lo) / std::log10(r.hi / r.lo);
  return float(std::min(t, 1.0));
}

// OpenImageIO's maps hold linear values (its knots are the published sRGB
// tables decoded), and the PNG stores display values: encoded here with the
// sRGB curve (IEC 61966-2-1), as OpenColorIO's exponent-with-linear
// transform, inverted. Built once.
void encodeSrgb(RgbCanvas& rgb) {
  static const OCIO::ConstCPUProcessorRcPtr encode = [] {
    OCIO::ExponentWithLinearTransformRcPtr curve = OCIO::ExponentWithLinearTransform::Create();
    curve->setGamma({2.4, 2.4, 2.4, 1.0});
    curve->setOffset({0.055, 0.055, 0.055, 0.0});
    curve->setDirection(OCIO::TRANSFORM_DIR_INVERSE);
    return OCIO::Config::CreateRaw()->getProcessor(curve)->getDefaultCPUProcessor();
  }();
  OCIO::PackedImageDesc desc(rgb.rgb.data(), rgb.width, rgb.height, 3);
  encode->apply(desc);
}

// Colours positions through the OpenImageIO map, sRGB-encoded; NaN
// positions become black.
RgbCanvas colourise(const std::vector<float>& t, int width, int height, const std::string& map) {
  std::vector<float> finite(t);
  for (float& v : finite)
    if (std::isnan(v)) v = 0.0f;
  RgbCanvas rgb{width, height, imageLibrary().colorMap(finite, map)};
  encodeSrgb(rgb);
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::isnan(t[i])) std::fill_n(&rgb.rgb[i * 3], 3, 0.0f);
  return rgb;
}

// The legend's levels (its ticks, and a grid's isolux contours): every
// decade in the range and, when it spans at most two decades, also 2, 3
// and 5 times each, so that a grid of one decade still shows contours.
std::vector<double> tickValues(const LuminanceRange& r) {
  const bool fine = std::log10(r.hi / r.lo) <= 2.0 + 1e-9;
  std::vector<double> ticks;
  for (int k = int(std::floor(std::log10(r.lo) + 1e-9)); k <= int(std::floor(std::log10(r.hi) + 1e-9)); ++k)
    for (double m : {1.0, 2.0, 3.0, 5.0}) {
      if (m > 1.0 && !fine) break;
      const double v = m * std::pow(10.0, k);
      if (v >= r.lo * (1 - 1e-9) && v <= r.hi * (1 + 1e-9)) ticks.push_back(v);
    }
  if (ticks.size() < 2) ticks = {r.lo, r.hi};
  return ticks;
}

// Pixels [x0, x1) x [y0, y1), clipped to the canvas.
void fillRect(RgbCanvas& canvas, int x0, int x1, int y0, int y1, const float* colour) {
  for (int y = std::max(y0, 0); y < std::min(y1, canvas.height); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, canvas.width); ++x)
      std::copy_n(colour, 3, &canvas.rgb[(std::size_t(y) * std::size_t(canvas.width) + std::size_t(x)) * 3]);
}

// `image` with its top-left at (x0, y0), clipped to the canvas.
void paste(RgbCanvas& canvas, int x0, int y0, const RgbCanvas& image) {
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const int cx = x0 + x, cy = y0 + y;
      if (cx < 0 || cy < 0 || cx >= canvas.width || cy >= canvas.height) continue;
      std::copy_n(&image.rgb[(std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 3], 3,
                  &canvas.rgb[(std::size_t(cy) * std::size_t(canvas.width) + std::size_t(cx)) * 3]);
    }
}

// Draws the colour bar, ticks and labels into the strip right of the image.
// Returns false when the labels could not be drawn (no font).
bool drawLegend(RgbCanvas& canvas, int x0, int height, int fontSize, const LuminanceRange& range,
                const std::string& map, const std::string& units) {
  const int top = fontSize * 5 / 2, bottom = height - fontSize;
  const int barX = x0 + fontSize, barW = fontSize * 6 / 5, barH = std::max(2, bottom - top);
  std::vector<float> t(std::size_t(barW) * barH);
  for (int y = 0; y < barH; ++y)
    for (int x = 0; x < barW; ++x) t[std::size_t(y) * barW + x] = 1.0f - float(y) / float(barH - 1);
  paste(canvas, barX, top, colourise(t, barW, barH, map));
  const ImageLibrary& library = imageLibrary();

  const float white[3] = {1, 1, 1};
  bool labelled = true;
  std::vector<double> ticks = tickValues(range);
  std::vector<std::string> labels = legendLabels(ticks);
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    double v = ticks[i];
    int y = top + int(std::lround((1.0 - scalePosition(v, range)) * (barH - 1)));
    fillRect(canvas, barX + barW, barX + barW + fontSize / 3, y, y + 1, white);
    labelled = labelled && library.drawText(canvas, barX + barW + fontSize / 2, y, labels[i], fontSize, kFont, white,
                                            TextAlignX::Left, TextAlignY::Center);
  }
  labelled = labelled && library.drawText(canvas, x0 + fontSize / 2, fontSize * 3 / 2, units, fontSize, kFont, white,
                                          TextAlignX::Left, TextAlignY::Baseline);
  return labelled;
}

}  // namespace

std::vector<std::string> legendLabels(const std::vector<double>& values) {
  // Plain decimals where every label has one of at most six digits before
  // or four after the point; otherwise every label in powers of ten.
  bool plain = std::all_of(values.begin(), values.end(), [](double v) { return v >= 1e-4 && v < 1e6; });
  std::vector<std::string> labels;
  for (double v : values) {
    if (plain) {
      labels.push_back(fmt::format("{:g}", v));
      continue;
    }
    std::string e = fmt::format("{:.2e}", v);  // "1.00e+07": drop the mantissa's trailing zeros
    std::size_t exp = e.find('e');
    std::string mantissa = e.substr(0, exp);
    while (mantissa.back() == '0') mantissa.pop_back();
    if (mantissa.back() == '.') mantissa.pop_back();
    labels.push_back(mantissa + e.substr(exp));
  }
  return labels;
}

void validateFalseColorOptions(const FalseColorOptions& o) {
  // The maps and the legend come from the OpenImageIO module: a missing
  // module fails here, before a render, not after it.
  (void)imageLibrary();
  if (std::find(kMaps.begin(), kMaps.end(), o.map) == kMaps.end())
    throw std::runtime_error("unknown false colour map '" + o.map + "' (maps: " + mapNames() + ")");
  for (const std::optional<double>& b : {o.minLuminance, o.maxLuminance})
    if (b && !(*b > 0.0 && std::isfinite(*b)))
      throw std::runtime_error(fmt::format("the false colour range needs positive luminances, got {}", *b));
  if (o.minLuminance && o.maxLuminance && !(*o.minLuminance < *o.maxLuminance))
    throw std::runtime_error(fmt::format("the false colour range {}:{} cd/m^2 is empty", *o.minLuminance,
                                         *o.maxLuminance));
  if (!(o.luminanceScale > 0.0 && std::isfinite(o.luminanceScale)))
    throw std::runtime_error("the false colour luminance scale must be positive (is the camera's exposure 0?)");
}

LuminanceRange falseColorRange(const Film& film, const FalseColorOptions& o) {
  validateFalseColorOptions(o);
  int cy = luminanceChannel(film);
  std::vector<double> positive;
  const PixelWindow window = film.window();
  for (int y = window.y0; y < window.y1; ++y)
    for (int x = window.x0; x < window.x1; ++x) {
      double v = film.mean(x, y, cy) * o.luminanceScale;
      if (v > 0.0 && std::isfinite(v)) positive.push_back(v);
    }
  double pLo = 0.01, pHi = 1.0;  // an image of no light: a nominal range
  if (!positive.empty()) {
    auto at = [&](double q) {
      auto it = positive.begin() + std::ptrdiff_t(q * double(positive.size() - 1));
      std::nth_element(positive.begin(), it, positive.end());
      return *it;
    };
    pLo = at(0.01);
    pHi = at(0.999);
  }
  double hi = std::pow(10.0, std::ceil(std::log10(pHi) - 1e-9));
  double lo = std::pow(10.0, std::floor(std::log10(pLo) + 1e-9));
  lo = std::clamp(lo, hi * std::pow(10.0, -kMaxDecades), hi / 10.0);
  if (o.maxLuminance) hi = *o.maxLuminance;
  if (o.minLuminance) lo = *o.minLuminance;
  // One bound given: keep the other at least a decade away.
  if (!(lo < hi)) {
    if (o.maxLuminance) lo = hi / 10.0;
    else hi = lo * 10.0;
  }
  return {lo, hi};
}

FalseColorImage falseColorImage(const Film& film, const FalseColorOptions& o) {
  LuminanceRange range = falseColorRange(film, o);
  int cy = luminanceChannel(film);
  // The pixels rendered (a crop's window), as the colour preview shows them.
  const PixelWindow window = film.window();
  const int w = window.width(), h = window.height();
  std::vector<float> t(std::size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double v = film.mean(window.x0 + x, window.y0 + y, cy) * o.luminanceScale;
      t[std::size_t(y) * w + x] = std::isfinite(v) ? scalePosition(v, range) : NAN;
    }
  const RgbCanvas image = colourise(t, w, h, o.map);

  FalseColorImage out;
  out.range = range;
  out.legendX = w;
  out.height = o.legend ? std::max(h, 200) : h;
  const int fontSize = std::clamp(out.height / 25, 11, 20);
  out.width = o.legend ? w + fontSize * 13 / 2 : w;
  RgbCanvas canvas{out.width, out.height, std::vector<float>(std::size_t(out.width) * std::size_t(out.height) * 3)};
  const float background[3] = {0.12f, 0.12f, 0.12f};
  fillRect(canvas, 0, out.width, 0, out.height, background);
  paste(canvas, 0, 0, image);
  if (o.grid && (o.grid->columns * o.grid->cellPixels != w || o.grid->rows * o.grid->cellPixels != h ||
                 o.grid->values.size() != std::size_t(o.grid->rows) * o.grid->columns))
    throw std::logic_error("a false-colour grid's cells do not tile its image");
  bool labelled = !o.grid || drawGridOverlay(canvas, *o.grid, tickValues(range), kFont);
  if (o.legend) labelled = drawLegend(canvas, w, out.height, fontSize, range, o.map, o.units) && labelled;
  if (!labelled)
    out.warning = "the labels were not drawn: OpenImageIO found no font '" + std::string(kFont) +
                  "' (install fonts-dejavu-core)";
  out.rgb = std::move(canvas.rgb);
  return out;
}

std::string writeFalseColorPng(const std::filesystem::path& path, const Film& film, const FalseColorOptions& o) {
  FalseColorImage image = falseColorImage(film, o);
  writePng8(path, image.width, image.height, image.rgb);
  return image.warning;
}

}  // namespace phosphor
