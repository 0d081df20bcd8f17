#pragma once
// One in-memory form for luminaire photometry, read from IES LM-63 or
// EULUMDAT files (photometric_file.h): luminous intensity in
// candela over the file's angle grid, symmetry already expanded.
//
// Frames (the luminaire's local frame; z is its vertical axis, x its
// length axis, as the standards define them):
//   Type C: gamma is the angle from nadir, nadir = -z; the C-plane angle
//     turns about z from C0 = +x towards C90 = +y (counterclockwise seen
//     from above). direction = (sin g cos C, sin g sin C, -cos g).
//   Type A: the polar axis is vertical (z). H turns about z from the beam
//     axis +x towards +y, V is the elevation above the x-y plane.
//     direction = (cos V cos H, cos V sin H, sin V).
//   Type B: the polar axis is the luminaire's width axis (y). V turns
//     about y from the beam axis +x towards +z (tilting the beam up), H is
//     the angle out of the x-z plane towards +y.
//     direction = (cos H cos V, sin H, cos H sin V).
// Outside the measured angles the intensity is zero.
//
// Interpolation is bilinear in (horizontal, vertical) angle: never
// negative, never above the table's peak, and its integral over the
// sphere is exact (luminousFlux). On a 1-degree table of I0 cos(gamma) it
// is within I0 (pi/180)^2 / 8 = 3.8e-5 I0 of the cosine everywhere.

#include <string>
#include <vector>

namespace phosphor {

enum class PhotometricType { C, B, A };

// The symmetry the file declared (before expansion), for reports.
enum class PhotometricSymmetry {
  None,            // every plane measured
  Axial,           // one plane: the same in every C-plane
  Bilateral0_180,  // mirror about the C0-C180 plane (type C), or about H = 0 (types A, B)
  Bilateral90_270, // mirror about the C90-C270 plane
  Quadrant,        // mirror about both planes
};

const char* photometricTypeName(PhotometricType type);      // "C", "B", "A"
const char* photometricSymmetryName(PhotometricSymmetry s);  // "bilateral (C0-C180 plane)", ...

struct LocalDirection {
  double x = 0.0, y = 0.0, z = 0.0;
};

struct PhotometricTable {
  PhotometricType type = PhotometricType::C;
  PhotometricSymmetry symmetry = PhotometricSymmetry::None;
  // Type C: C-plane angles, 0 to 360 inclusive after expansion (the 360
  // column repeats 0 so the interpolation wraps). Types A, B: H, ascending.
  std::vector<double> horizontalDeg;
  // Type C: gamma, ascending within [0, 180]. Types A, B: V within [-90, 90].
  std::vector<double> verticalDeg;
  // candela[h * verticalDeg.size() + v], all finite and >= 0.
  std::vector<double> candela;

  double at(std::size_t h, std::size_t v) const { return candela[h * verticalDeg.size() + v]; }

  // Luminous intensity (cd) towards `d` (need not be unit length; a zero
  // or non-finite `d` gives 0), bilinear between the table's angles, zero
  // outside them.
  double intensity(LocalDirection d) const;
  // The same at the table's own angles (degrees).
  double intensityAt(double horizontalDeg, double verticalDeg) const;

  // Total luminous flux (lm): the exact integral of the bilinear
  // interpolant over the sphere.
  double luminousFlux() const;

  // The largest table value and where it is (degrees).
  struct Peak {
    double candela = 0.0, horizontalDeg = 0.0, verticalDeg = 0.0;
  };
  Peak peak() const;
  // The unit direction of a table angle pair, in the frame above.
  LocalDirection direction(double horizontalDeg, double verticalDeg) const;
};

// Builds the full table from the planes a file stores. Type C:
// `storedHorizontal` must follow one of the symmetries (a single plane;
// 0..90; 0..180; 90..270; 0..360, the last either 360 or short of it, then
// 0 is repeated at 360). Types A, B: -90..90, or 0..90 mirrored to -90..90.
// `storedCandela` is [h * vertical.size() + v]. Throws std::invalid_argument
// with a sentence the readers put after the file and line.
PhotometricTable expandSymmetry(PhotometricType type, PhotometricSymmetry symmetry,
                                const std::vector<double>& storedHorizontal,
                                std::vector<double> vertical, const std::vector<double>& storedCandela);

// The symmetry that an IES file's horizontal angles declare (by the first
// and last angle). Throws std::invalid_argument naming the rule broken.
PhotometricSymmetry iesSymmetry(PhotometricType type, const std::vector<double>& horizontal);

}  // namespace phosphor
