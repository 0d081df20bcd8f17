#pragma once
// Irradiance sensors declared in a scene, for lighting studies: points and
// rectangular grids of points, each with a position and a normal, measuring
// the irradiance over its hemisphere (integrators/irradiance/).
//
//   "sensors": {
//     "spp": 4096,
//     "spectral_bins": {"count": 40, "range": [380, 780]},
//     "points": [{"name": "eye", "position": [0, 1.2, 0.5], "normal": [0, 0, -1]}],
//     "grids": [{"name": "desk", "center": [0, 0.75, 0], "normal": [0, 1, 0],
//                "size": [1.6, 0.8], "spacing": 0.1, "width_axis": [1, 0, 0]}]
//   }
//
// A grid of size w × h and spacing s has round(w/s) × round(h/s) cells
// (at least one each way), and a point at the centre of each cell, as
// lighting calculation grids are laid out; rows run along width_axis.

#include <string>
#include <vector>

#include "core/math.h"
#include "core/scene/params/source_location.h"

namespace phosphor {

struct IrradianceGridDesc {
  std::string name;
  SourceLocation where;
  Vec3 center{0.0f}, normal{0.0f, 1.0f, 0.0f}, widthAxis{1.0f, 0.0f, 0.0f};
  float width = 1.0f, height = 1.0f, spacing = 0.1f;
  int columns = 1, rows = 1;  // derived from size and spacing

  // The cell centres, row by row (rows along widthAxis).
  std::vector<Vec3> points() const;
};

struct IrradiancePointDesc {
  std::string name;
  SourceLocation where;
  Vec3 position{0.0f}, normal{0.0f, 1.0f, 0.0f};
};

struct IrradianceSensorsDesc {
  int spp = 4096;  // samples per sensor point
  int spectralBins = 0;
  double spectralLo = 380.0, spectralHi = 780.0;
  std::vector<IrradiancePointDesc> points;
  std::vector<IrradianceGridDesc> grids;

  bool empty() const { return points.empty() && grids.empty(); }
};

}  // namespace phosphor
