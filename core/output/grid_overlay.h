#pragma once
// What a lighting tool draws over a sensor grid's false-colour map: each
// cell's value printed in the cell, and isolux contours at the legend's
// levels. Used by falsecolor_preview.cpp; declared here for its tests.
//
// The contours follow the bilinear interpolation of the cell values, which
// sit at the cells' centres (constant beyond the outermost centres), at
// every pixel: marching squares at the pixel scale. A pixel and its right
// or lower neighbour are both on the line at level L when the interpolated
// values at their centres lie on either side of L (one ≥ L, the other
// < L), so each line is two pixels wide and passes where the field crosses
// L. Lines and labels are black or white, whichever contrasts with the map
// under them, so they read on every colour map.

#include <cstdint>
#include <string>
#include <vector>

#include "core/output/falsecolor_preview.h"
#include "core/render/shared/image_library.h"

namespace phosphor {

// The interpolated value at image point (x, y) in pixels (pixel i's centre
// is i + 0.5; x right, y down, the grid's top-left corner at 0, 0).
double gridValueAt(const FalseColorGrid& grid, double x, double y);

// The pixels of the contour at `level`: a mask of the grid's image size
// (columns · cellPixels by rows · cellPixels), row-major, 1 on the line.
std::vector<std::uint8_t> contourPixels(const FalseColorGrid& grid, double level);

// The cells' labels: each value to three significant digits, all in the
// one format that legendLabels chooses for them.
std::vector<std::string> cellLabels(const FalseColorGrid& grid);

// Draws the contours at `levels` and, when they fit in the cells, the
// labels into `canvas`, whose top-left holds the grid's map. Returns false
// when the labels could not be drawn for want of the font.
bool drawGridOverlay(RgbCanvas& canvas, const FalseColorGrid& grid, const std::vector<double>& levels,
                     const char* font);

}  // namespace phosphor
