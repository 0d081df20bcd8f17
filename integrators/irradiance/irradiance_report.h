#pragma once
// Writing lighting-study results: a CSV row per sensor point, a JSON file
// with every value and the grids' summaries, and a false-colour image per
// grid. The summary is what lighting design reports (EN 12464-1 style):
// minimum, average and maximum illuminance over the grid's points and the
// uniformity U0 = min / average, and the same for melanopic EDI.

#include <filesystem>

#include "integrators/irradiance/irradiance_results.h"

namespace phosphor {

struct GridSummary {
  double minimum = 0, average = 0, maximum = 0, uniformity = 0;  // U0 = min / avg (0 when avg is 0)
};

// Over the grid's readings of illuminance (alpha < 0) or of α-opic EDI, of
// the combined light (group < 0) or of one light group.
GridSummary summarizeGrid(const IrradianceResults& results, const IrradianceGrid& grid, int alpha = -1,
                          int group = -1);

void writeIrradianceCsv(const std::filesystem::path& path, const IrradianceResults& results);
void writeIrradianceJson(const std::filesystem::path& path, const IrradianceResults& results);
// The grid's illuminance in lx on the false-colour log scale with a legend
// (core/output/falsecolor_preview.h), each point a square of cellPixels (0:
// 40 px, fewer for grids of over 40 points a side) with its value printed
// in it where it fits, and isolux contours at the legend's levels.
void writeGridFalseColor(const std::filesystem::path& path, const IrradianceResults& results,
                         const IrradianceGrid& grid, int cellPixels = 0);

}  // namespace phosphor
