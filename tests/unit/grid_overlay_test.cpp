// A sensor grid's false-colour map with its isolux contours and cell values
// (core/output/grid_overlay.h), against closed forms: cell values that rise
// linearly along the columns, a + b·c, interpolate bilinearly to the
// straight line f(x) = a + b·(x/cell − ½) between the outer cell centres,
// so the contour at level L lies at x* = cell·((L − a)/b + ½) in every
// row, and the drawn line must be exactly the two pixels whose centres
// bracket x*; the same with the gradient along the rows. The labels are
// checked to change the map inside each cell and nowhere on the cells'
// borders.

#include <gtest/gtest.h>

#include <cmath>

#include "core/output/falsecolor_preview.h"
#include "core/output/grid_overlay.h"

namespace phosphor {
namespace {

constexpr int kCell = 20;

// Values a + b·(c or r), row-major, top row first.
FalseColorGrid gradient(int rows, int columns, double a, double b, bool alongColumns) {
  FalseColorGrid g;
  g.rows = rows;
  g.columns = columns;
  g.cellPixels = kCell;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) g.values.push_back(a + b * (alongColumns ? c : r));
  return g;
}

// The film of the cells, as writeGridFalseColor builds it, and the image.
FalseColorImage imageOf(const FalseColorGrid& g, bool contours, bool labels) {
  Film film(g.columns * g.cellPixels, g.rows * g.cellPixels, {"Y"});
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x)
      film.add(x, y, &g.values[std::size_t(y / g.cellPixels) * g.columns + x / g.cellPixels]);
  FalseColorOptions o;
  o.units = "lx";
  o.legend = false;
  o.minLuminance = 10.0;
  o.maxLuminance = 1000.0;  // two decades: levels 10, 20, 30, 50, 100, 200, 300, 500, 1000
  if (contours || labels) {
    o.grid = g;
    o.grid->contours = contours;
    o.grid->labels = labels;
  }
  return falseColorImage(film, o);
}

bool differs(const FalseColorImage& a, const FalseColorImage& b, int x, int y) {
  for (int k = 0; k < 3; ++k) {
    std::size_t i = (std::size_t(y) * a.width + x) * 3 + k;
    if (a.rgb[i] != b.rgb[i]) return true;
  }
  return false;
}

TEST(GridOverlay, BilinearValuesAreTheLinearFieldBetweenTheCellCentres) {
  FalseColorGrid g = gradient(4, 8, 20.0, 40.0, true);
  for (double x : {10.0, 13.0, 50.0, 77.7, 150.0})
    EXPECT_NEAR(gridValueAt(g, x, 33.0), 20.0 + 40.0 * (x / kCell - 0.5), 1e-9) << x;
  EXPECT_DOUBLE_EQ(gridValueAt(g, 0.5, 0.5), 20.0);        // before the first centre: its value
  EXPECT_DOUBLE_EQ(gridValueAt(g, 159.5, 79.5), 300.0);    // beyond the last
}

TEST(GridOverlay, ContoursPassWhereTheInterpolatedValueCrossesTheLevel) {
  struct Case {
    bool alongColumns;
    int rows, columns;
  };
  for (const Case& c : {Case{true, 4, 8}, Case{false, 8, 4}}) {
    // 20 … 300 lx: of the levels 30, 50, 100, 200 and 300 are crossed (300
    // at the last centre, beyond which the field stays 300 ≥ 300); 20 is
    // not, as the field is 20 up to the first centre and above it after.
    FalseColorGrid g = gradient(c.rows, c.columns, 20.0, 40.0, c.alongColumns);
    FalseColorImage plain = imageOf(g, false, false), lined = imageOf(g, true, false);
    ASSERT_EQ(plain.width, lined.width);
    const int length = (c.alongColumns ? c.columns : c.rows) * kCell;
    std::vector<bool> expected(std::size_t(length), false);
    for (double level : {30.0, 50.0, 100.0, 200.0, 300.0}) {
      const double crossing = kCell * ((level - 20.0) / 40.0 + 0.5);  // x* (or y*), pixels
      const int before = int(std::floor(crossing - 0.5));  // centres: before + ½ < x* ≤ before + 1½
      expected[std::size_t(before)] = expected[std::size_t(before) + 1] = true;
    }
    int marked = 0;
    for (int y = 0; y < lined.height; ++y)
      for (int x = 0; x < lined.width; ++x) {
        const int along = c.alongColumns ? x : y;
        EXPECT_EQ(differs(plain, lined, x, y), expected[std::size_t(along)])
            << (c.alongColumns ? "columns" : "rows") << ": pixel " << x << ", " << y;
        marked += differs(plain, lined, x, y);
      }
    EXPECT_EQ(marked, 10 * (c.alongColumns ? lined.height : lined.width));
  }
}

TEST(GridOverlay, EachCellShowsItsValue) {
  FalseColorGrid g = gradient(3, 5, 120.0, 30.0, true);
  g.cellPixels = 40;
  EXPECT_EQ(cellLabels(g)[0], "120");
  FalseColorImage plain = imageOf(g, false, false), labelled = imageOf(g, false, true);
  EXPECT_TRUE(labelled.warning.empty()) << labelled.warning;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.columns; ++c) {
      int inside = 0, border = 0;
      for (int y = r * 40; y < (r + 1) * 40; ++y)
        for (int x = c * 40; x < (c + 1) * 40; ++x) {
          const bool edge = x == c * 40 || x == c * 40 + 39 || y == r * 40 || y == r * 40 + 39;
          (edge ? border : inside) += differs(plain, labelled, x, y);
        }
      EXPECT_GT(inside, 20) << "cell " << r << ", " << c << " has no label";
      EXPECT_EQ(border, 0) << "cell " << r << ", " << c << "'s label overflows it";
    }
}

TEST(GridOverlay, LabelsRoundToThreeDigitsInTheLegendsFormat) {
  FalseColorGrid g;
  g.rows = 1;
  g.columns = 4;
  g.cellPixels = 40;
  g.values = {324.817, 0.0123456, 12345.0, 7.0};
  EXPECT_EQ(cellLabels(g), (std::vector<std::string>{"325", "0.0123", "12300", "7"}));
  g.values = {324.817, 2.5e7, 1.0, 0.5};  // one beyond plain decimals: all in powers of ten
  EXPECT_EQ(cellLabels(g), (std::vector<std::string>{"3.25e+02", "2.5e+07", "1e+00", "5e-01"}));
}

TEST(GridOverlay, CellsTooSmallForTheirValuesGetNone) {
  FalseColorGrid g = gradient(2, 3, 123.0, 1.0, true);
  g.cellPixels = 12;  // a font of 8 px at least: "123" does not fit in 8 px
  FalseColorImage plain = imageOf(g, false, false), labelled = imageOf(g, false, true);
  EXPECT_EQ(plain.rgb, labelled.rgb);
}

}  // namespace
}  // namespace phosphor
