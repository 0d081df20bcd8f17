#pragma once
// False-colour luminance previews, as lighting designers read them: the
// film's luminance Y in cd/m² on a logarithmic scale through a colour map,
// with a legend strip on the right labelled in cd/m² at every decade.
//
// The colour map is one of OpenImageIO's (ImageBufAlgo::color_map; "turbo"
// by default, or the perceptually uniform "viridis", "inferno", "magma",
// "plasma"), sRGB-encoded as the published maps are (OpenImageIO holds
// them linear), and the labels are drawn with OpenImageIO's render_text.
// Luminance below the range takes the map's first colour, above it the last;
// non-finite pixels are black, so they stand out. The image is the film's
// window (a crop's pixels, else the whole image), as the colour preview's.
// A sensor grid's map also carries its cell values and isolux contours
// (FalseColorGrid).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/render/film.h"

namespace phosphor {

// A sensor grid shown as square cells of cellPixels (the film holds them
// so), with its values, in the legend's unit, row-major as shown (the top
// row first): core/output/grid_overlay.h prints them in the cells and
// draws isolux contours at the legend's levels.
struct FalseColorGrid {
  int rows = 0, columns = 0, cellPixels = 0;
  std::vector<double> values;
  bool contours = true, labels = true;
};

struct FalseColorOptions {
  std::string map = "turbo";
  std::optional<double> minLuminance, maxLuminance;  // cd/m²; none: from the image
  double luminanceScale = 1.0;                       // film Y to cd/m² (1 / the camera's exposure)
  bool legend = true;
  std::string units = "cd/m^2";  // the legend's title (a sensor grid's is "lx")
  std::optional<FalseColorGrid> grid;  // a sensor grid's cell values and contours over the map
};

struct LuminanceRange {
  double lo, hi;  // cd/m², 0 < lo < hi
};

// Checks the map name and the range now, before a long render
// (std::runtime_error listing the valid map names).
void validateFalseColorOptions(const FalseColorOptions& options);

// The range shown: the options' bounds where given; otherwise the decades
// that bracket the image's 1st and 99.9th percentiles of positive
// luminance, at most six decades (the top kept), one decade at least.
LuminanceRange falseColorRange(const Film& film, const FalseColorOptions& options);

struct FalseColorImage {
  int width = 0, height = 0;
  std::vector<float> rgb;  // interleaved display values in [0, 1]
  LuminanceRange range{};
  int legendX = 0;      // first column of the legend strip
  std::string warning;  // non-empty when the legend's labels could not be drawn
};

// The film must have a luminance channel Y (a CIE observer sensor).
FalseColorImage falseColorImage(const Film& film, const FalseColorOptions& options);

// Writes the false-colour PNG atomically; returns the image's warning.
std::string writeFalseColorPng(const std::filesystem::path& path, const Film& film, const FalseColorOptions& options);

// The legend's labels, in one number format: plain decimals ("0.01", "1",
// "100000") when every value allows it, else all in powers of ten
// ("1e-06", "1e-05", "2.5e+07").
std::vector<std::string> legendLabels(const std::vector<double>& values);

}  // namespace phosphor
