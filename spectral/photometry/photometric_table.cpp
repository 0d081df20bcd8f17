#include "photometric_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "spectral/text.h"

namespace phosphor {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// Angles closer than this (degrees) are the same angle after a mirror.
constexpr double kSameAngle = 1e-9;

bool near(double a, double b) { return std::abs(a - b) <= 1e-6; }

// Index i with grid[i] <= x <= grid[i + 1] and the fraction between them;
// false outside the grid (a single-value grid holds only that value).
bool locate(const std::vector<double>& grid, double x, std::size_t& i, double& t) {
  if (grid.size() == 1) {
    i = 0, t = 0.0;
    return near(x, grid[0]);
  }
  if (x < grid.front() || x > grid.back()) return false;
  auto upper = std::upper_bound(grid.begin(), grid.end(), x);
  i = upper == grid.end() ? grid.size() - 2 : std::size_t(upper - grid.begin()) - 1;
  double span = grid[i + 1] - grid[i];
  t = std::clamp((x - grid[i]) / span, 0.0, 1.0);
  return true;
}

// The two moments of a linear hat over [a, b] (radians) against w(x):
// m0 = ∫ (1 - s) w dx, m1 = ∫ s w dx, s = (x - a) / (b - a), with
// w = sin x (the polar angle of type C) or cos x (the latitudes of A, B).
std::pair<double, double> hatMoments(double a, double b, bool sine) {
  double d = b - a;
  double whole = sine ? std::cos(a) - std::cos(b) : std::sin(b) - std::sin(a);
  double m1 = sine ? (-d * std::cos(b) + std::sin(b) - std::sin(a)) / d
                   : (d * std::sin(b) + std::cos(b) - std::cos(a)) / d;
  return {whole - m1, m1};
}

}  // namespace

const char* photometricTypeName(PhotometricType type) {
  switch (type) {
    case PhotometricType::C: return "C";
    case PhotometricType::B: return "B";
    case PhotometricType::A: return "A";
  }
  return "?";
}

const char* photometricSymmetryName(PhotometricSymmetry s) {
  switch (s) {
    case PhotometricSymmetry::None: return "none (every plane measured)";
    case PhotometricSymmetry::Axial: return "axial (one plane, the same all round)";
    case PhotometricSymmetry::Bilateral0_180: return "bilateral (mirror about the 0-180 plane)";
    case PhotometricSymmetry::Bilateral90_270: return "bilateral (mirror about the C90-C270 plane)";
    case PhotometricSymmetry::Quadrant: return "quadrant (mirror about C0-C180 and C90-C270)";
  }
  return "?";
}

PhotometricSymmetry iesSymmetry(PhotometricType type, const std::vector<double>& h) {
  double first = h.front(), last = h.back();
  if (type != PhotometricType::C) {
    if (near(first, 0.0) && near(last, 90.0)) return PhotometricSymmetry::Bilateral0_180;
    if (near(first, -90.0) && near(last, 90.0)) return PhotometricSymmetry::None;
    throw std::invalid_argument("type A and B horizontal angles must run from -90 (or 0) to 90, found " +
                                formatNumber(first) + " to " + formatNumber(last));
  }
  if (h.size() == 1) {
    if (near(last, 0.0)) return PhotometricSymmetry::Axial;
    throw std::invalid_argument("a single horizontal angle must be 0 (axial symmetry), found " + formatNumber(last));
  }
  if (near(first, 90.0) && near(last, 270.0)) return PhotometricSymmetry::Bilateral90_270;
  if (!near(first, 0.0))
    throw std::invalid_argument("type C horizontal angles must start at 0 (or run 90 to 270), found " +
                                formatNumber(first));
  if (near(last, 90.0)) return PhotometricSymmetry::Quadrant;
  if (near(last, 180.0)) return PhotometricSymmetry::Bilateral0_180;
  if (near(last, 360.0)) return PhotometricSymmetry::None;
  throw std::invalid_argument("the last type C horizontal angle must be 0, 90, 180 or 360 (the symmetry), found " +
                              formatNumber(last));
}

PhotometricTable expandSymmetry(PhotometricType type, PhotometricSymmetry symmetry,
                                const std::vector<double>& stored, std::vector<double> vertical,
                                const std::vector<double>& storedCandela) {
  std::size_t nv = vertical.size();
  if (stored.empty() || nv == 0 || storedCandela.size() != stored.size() * nv)
    throw std::invalid_argument("the candela table does not match its angle counts");
  // Every angle of the full circle (or the full H range) with the stored
  // plane it copies.
  std::vector<std::pair<double, std::size_t>> planes;
  auto add = [&](double angle, std::size_t source) { planes.emplace_back(angle, source); };
  for (std::size_t i = 0; i < stored.size(); ++i) {
    double a = stored[i];
    switch (symmetry) {
      case PhotometricSymmetry::None: add(a, i); break;
      case PhotometricSymmetry::Axial: add(0.0, i), add(360.0, i); break;
      case PhotometricSymmetry::Bilateral0_180:
        if (type == PhotometricType::C) add(a, i), add(360.0 - a, i);
        else add(a, i), add(-a, i);
        break;
      case PhotometricSymmetry::Bilateral90_270: add(a, i), add(std::fmod(540.0 - a, 360.0), i); break;
      case PhotometricSymmetry::Quadrant: add(a, i), add(180.0 - a, i), add(180.0 + a, i), add(360.0 - a, i); break;
    }
  }
  if (type == PhotometricType::C) {
    // The seam: 0 and 360 are the same plane, present at both ends.
    for (std::size_t k = 0, n = planes.size(); k < n; ++k) {
      if (std::abs(planes[k].first) <= kSameAngle) add(360.0, planes[k].second);
      if (std::abs(planes[k].first - 360.0) <= kSameAngle) add(0.0, planes[k].second);
    }
  }
  std::stable_sort(planes.begin(), planes.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  PhotometricTable table;
  table.type = type;
  table.symmetry = symmetry;
  table.verticalDeg = std::move(vertical);
  for (const auto& [angle, source] : planes) {
    if (!table.horizontalDeg.empty() && angle - table.horizontalDeg.back() <= kSameAngle) continue;
    table.horizontalDeg.push_back(angle);
    table.candela.insert(table.candela.end(), storedCandela.begin() + long(source * nv),
                         storedCandela.begin() + long((source + 1) * nv));
  }
  return table;
}

LocalDirection PhotometricTable::direction(double h, double v) const {
  double hr = h * kDeg, vr = v * kDeg;
  switch (type) {
    case PhotometricType::C: return {std::sin(vr) * std::cos(hr), std::sin(vr) * std::sin(hr), -std::cos(vr)};
    case PhotometricType::A: return {std::cos(vr) * std::cos(hr), std::cos(vr) * std::sin(hr), std::sin(vr)};
    case PhotometricType::B: return {std::cos(hr) * std::cos(vr), std::sin(hr), std::cos(hr) * std::sin(vr)};
  }
  return {};
}

double PhotometricTable::intensityAt(double h, double v) const {
  std::size_t ih, iv;
  double th, tv;
  if (!locate(horizontalDeg, h, ih, th) || !locate(verticalDeg, v, iv, tv)) return 0.0;
  std::size_t ih1 = horizontalDeg.size() > 1 ? ih + 1 : ih, iv1 = verticalDeg.size() > 1 ? iv + 1 : iv;
  return (1 - th) * ((1 - tv) * at(ih, iv) + tv * at(ih, iv1)) + th * ((1 - tv) * at(ih1, iv) + tv * at(ih1, iv1));
}

double PhotometricTable::intensity(LocalDirection d) const {
  double length = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  if (!(length > 0.0) || !std::isfinite(length)) return 0.0;  // no direction: no light, never NaN
  double x = d.x / length, y = d.y / length, z = d.z / length;
  auto asinDeg = [](double s) { return std::asin(std::clamp(s, -1.0, 1.0)) / kDeg; };
  switch (type) {
    case PhotometricType::C: {
      double gamma = std::acos(std::clamp(-z, -1.0, 1.0)) / kDeg;
      double c = std::atan2(y, x) / kDeg;
      if (c < 0.0) c += 360.0;
      return intensityAt(c, gamma);
    }
    case PhotometricType::A: return intensityAt(std::atan2(y, x) / kDeg, asinDeg(z));
    case PhotometricType::B: return intensityAt(asinDeg(y), std::atan2(z, x) / kDeg);
  }
  return 0.0;
}

double PhotometricTable::luminousFlux() const {
  // A table with one angle on an axis has no extent there: a single
  // gamma (or V) carries no flux, a single plane only occurs expanded.
  std::size_t nh = horizontalDeg.size(), nv = verticalDeg.size();
  if (nh < 2 || nv < 2) return 0.0;
  // The solid-angle weight lies on the vertical axis for types C (sin of
  // the polar angle) and A (cos of the elevation), on H for type B.
  bool weightOnVertical = type != PhotometricType::B;
  bool sine = type == PhotometricType::C;
  double flux = 0.0;
  for (std::size_t h = 0; h + 1 < nh; ++h)
    for (std::size_t v = 0; v + 1 < nv; ++v) {
      double h0 = horizontalDeg[h] * kDeg, h1 = horizontalDeg[h + 1] * kDeg;
      double v0 = verticalDeg[v] * kDeg, v1 = verticalDeg[v + 1] * kDeg;
      double i00 = at(h, v), i01 = at(h, v + 1), i10 = at(h + 1, v), i11 = at(h + 1, v + 1);
      if (weightOnVertical) {
        auto [m0, m1] = hatMoments(v0, v1, sine);
        flux += (h1 - h0) * (0.5 * (i00 + i10) * m0 + 0.5 * (i01 + i11) * m1);
      } else {
        auto [m0, m1] = hatMoments(h0, h1, false);
        flux += (v1 - v0) * (0.5 * (i00 + i01) * m0 + 0.5 * (i10 + i11) * m1);
      }
    }
  return flux;
}

PhotometricTable::Peak PhotometricTable::peak() const {
  Peak p;
  for (std::size_t h = 0; h < horizontalDeg.size(); ++h)
    for (std::size_t v = 0; v < verticalDeg.size(); ++v)
      if (at(h, v) > p.candela) p = {at(h, v), horizontalDeg[h], verticalDeg[v]};
  return p;
}

}  // namespace phosphor
