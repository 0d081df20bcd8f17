#include "color_difference.h"

#include <cmath>

namespace phosphor {
namespace {

constexpr double kPi = 3.14159265358979323846;

double degrees(double radians) { return radians * 180.0 / kPi; }
double radians(double degrees) { return degrees * kPi / 180.0; }

// CIE 1976 lightness companding: cube root above (6/29)³, linear below.
double labF(double t) {
  constexpr double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
}

// Hue angle in degrees in [0, 360); 0 for a neutral.
double hue(double a, double b) {
  if (a == 0.0 && b == 0.0) return 0.0;
  double h = degrees(std::atan2(b, a));
  return h < 0.0 ? h + 360.0 : h;
}

}  // namespace

Lab labFromXyz(double X, double Y, double Z, double wx, double wy, double wz) {
  double fx = labF(X / wx), fy = labF(Y / wy), fz = labF(Z / wz);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

double ciede2000(const Lab& c1, const Lab& c2) {
  // Sharma et al. 2005, equations (2)–(22); kL = kC = kH = 1.
  double cBar = 0.5 * (std::hypot(c1.a, c1.b) + std::hypot(c2.a, c2.b));
  double c7 = std::pow(cBar, 7.0);
  double g = 0.5 * (1.0 - std::sqrt(c7 / (c7 + std::pow(25.0, 7.0))));
  double a1 = (1.0 + g) * c1.a, a2 = (1.0 + g) * c2.a;
  double C1 = std::hypot(a1, c1.b), C2 = std::hypot(a2, c2.b);
  double h1 = hue(a1, c1.b), h2 = hue(a2, c2.b);

  double dL = c2.L - c1.L, dC = C2 - C1;
  double dh = 0.0;
  if (C1 * C2 != 0.0) {
    dh = h2 - h1;
    if (dh > 180.0) dh -= 360.0;
    else if (dh < -180.0) dh += 360.0;
  }
  double dH = 2.0 * std::sqrt(C1 * C2) * std::sin(radians(dh / 2.0));

  double lBar = 0.5 * (c1.L + c2.L), CBar = 0.5 * (C1 + C2);
  double hBar = h1 + h2;
  if (C1 * C2 != 0.0) {
    if (std::abs(h1 - h2) <= 180.0) hBar /= 2.0;
    else hBar = hBar < 360.0 ? (hBar + 360.0) / 2.0 : (hBar - 360.0) / 2.0;
  }
  double t = 1.0 - 0.17 * std::cos(radians(hBar - 30.0)) + 0.24 * std::cos(radians(2.0 * hBar)) +
             0.32 * std::cos(radians(3.0 * hBar + 6.0)) - 0.20 * std::cos(radians(4.0 * hBar - 63.0));
  double dTheta = 30.0 * std::exp(-std::pow((hBar - 275.0) / 25.0, 2.0));
  double cBar7 = std::pow(CBar, 7.0);
  double rC = 2.0 * std::sqrt(cBar7 / (cBar7 + std::pow(25.0, 7.0)));
  double l50 = (lBar - 50.0) * (lBar - 50.0);
  double sL = 1.0 + 0.015 * l50 / std::sqrt(20.0 + l50);
  double sC = 1.0 + 0.045 * CBar, sH = 1.0 + 0.015 * CBar * t;
  double rT = -std::sin(radians(2.0 * dTheta)) * rC;
  double l = dL / sL, c = dC / sC, h = dH / sH;
  return std::sqrt(l * l + c * c + h * h + rT * c * h);
}

}  // namespace phosphor
