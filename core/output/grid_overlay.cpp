#include "grid_overlay.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace phosphor {
namespace {

// Black on light colours, white on dark ones: by the luma of the display
// (sRGB-encoded) values under the mark.
void contrastingColour(const RgbCanvas& canvas, int x, int y, float* out) {
  const float* c = &canvas.rgb[(std::size_t(y) * std::size_t(canvas.width) + std::size_t(x)) * 3];
  const float luma = 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2];
  const float v = luma > 0.45f ? 0.0f : 1.0f;
  out[0] = out[1] = out[2] = v;
}

double roundToSignificant(double v, int digits) {
  if (v == 0.0 || !std::isfinite(v)) return v;
  const double scale = std::pow(10.0, digits - 1 - int(std::floor(std::log10(std::abs(v)))));
  return std::round(v * scale) / scale;
}

// `colours`: per cell, chosen from the map before the contours were drawn.
bool drawLabels(RgbCanvas& canvas, const FalseColorGrid& g, const std::vector<float>& colours, const char* font) {
  const ImageLibrary& library = imageLibrary();
  const std::vector<std::string> labels = cellLabels(g);
  std::size_t widest = 0;
  for (std::size_t i = 1; i < labels.size(); ++i)
    if (labels[i].size() > labels[widest].size()) widest = i;
  // The largest font, from a third of the cell down to 8 px, whose widest
  // label leaves a 2 px margin in the cell; none fits: no labels.
  for (int size = std::min(16, g.cellPixels / 3); size >= 8; --size) {
    std::optional<TextBox> box = library.textSize(labels[widest], size, font);
    if (!box) return false;
    if (box->width > g.cellPixels - 4 || box->height > g.cellPixels - 4) continue;
    for (int r = 0; r < g.rows; ++r)
      for (int c = 0; c < g.columns; ++c) {
        const int x = c * g.cellPixels + g.cellPixels / 2, y = r * g.cellPixels + g.cellPixels / 2;
        const std::size_t cell = std::size_t(r) * g.columns + c;
        if (!library.drawText(canvas, x, y, labels[cell], size, font, &colours[cell * 3], TextAlignX::Center,
                              TextAlignY::Center))
          return false;
      }
    return true;
  }
  return true;
}

}  // namespace

double gridValueAt(const FalseColorGrid& g, double x, double y) {
  // Cell (r, c)'s value sits at ((c + 0.5) · cell, (r + 0.5) · cell).
  const double u = std::clamp(x / g.cellPixels - 0.5, 0.0, double(g.columns - 1));
  const double v = std::clamp(y / g.cellPixels - 0.5, 0.0, double(g.rows - 1));
  const int c0 = std::min(int(u), g.columns - 1), r0 = std::min(int(v), g.rows - 1);
  const int c1 = std::min(c0 + 1, g.columns - 1), r1 = std::min(r0 + 1, g.rows - 1);
  const double fu = u - c0, fv = v - r0;
  auto at = [&](int r, int c) { return g.values[std::size_t(r) * g.columns + c]; };
  return (1 - fv) * ((1 - fu) * at(r0, c0) + fu * at(r0, c1)) + fv * ((1 - fu) * at(r1, c0) + fu * at(r1, c1));
}

std::vector<std::uint8_t> contourPixels(const FalseColorGrid& g, double level) {
  const int w = g.columns * g.cellPixels, h = g.rows * g.cellPixels;
  std::vector<std::uint8_t> above(std::size_t(w) * h), mask(std::size_t(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) above[std::size_t(y) * w + x] = gridValueAt(g, x + 0.5, y + 0.5) >= level;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      if (x + 1 < w && above[i] != above[i + 1]) mask[i] = mask[i + 1] = 1;
      if (y + 1 < h && above[i] != above[i + std::size_t(w)]) mask[i] = mask[i + std::size_t(w)] = 1;
    }
  return mask;
}

std::vector<std::string> cellLabels(const FalseColorGrid& g) {
  std::vector<double> rounded;
  for (double v : g.values) rounded.push_back(roundToSignificant(v, 3));
  return legendLabels(rounded);
}

bool drawGridOverlay(RgbCanvas& canvas, const FalseColorGrid& g, const std::vector<double>& levels,
                     const char* font) {
  const int w = g.columns * g.cellPixels, h = g.rows * g.cellPixels;
  std::vector<float> labelColours(std::size_t(g.rows) * g.columns * 3);
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.columns; ++c)
      contrastingColour(canvas, c * g.cellPixels + g.cellPixels / 2, r * g.cellPixels + g.cellPixels / 2,
                        &labelColours[(std::size_t(r) * g.columns + c) * 3]);
  if (g.contours) {
    std::vector<std::uint8_t> line(std::size_t(w) * h, 0);
    for (double level : levels) {
      std::vector<std::uint8_t> m = contourPixels(g, level);
      for (std::size_t i = 0; i < m.size(); ++i) line[i] |= m[i];
    }
    // Colours chosen from the map before any line is drawn over it.
    std::vector<float> colours(std::size_t(w) * h * 3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (line[std::size_t(y) * w + x]) contrastingColour(canvas, x, y, &colours[(std::size_t(y) * w + x) * 3]);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (line[std::size_t(y) * w + x])
          std::copy_n(&colours[(std::size_t(y) * w + x) * 3], 3,
                      &canvas.rgb[(std::size_t(y) * std::size_t(canvas.width) + std::size_t(x)) * 3]);
  }
  return !g.labels || drawLabels(canvas, g, labelColours, font);
}

}  // namespace phosphor
