#pragma once
// Inputs shared by the material tests: directions, random numbers and
// ready-made materials (spectral inputs are in spectrum_fixtures.h).
// Header-only; no test logic.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/render/materials/material.h"
#include "support/chi_square.h"
#include "support/spectrum_fixtures.h"

namespace phosphor::test {

// Unit direction from polar angle θ and azimuth φ in degrees.
inline Vec3 direction(double thetaDeg, double phiDeg) {
  double t = thetaDeg * std::numbers::pi / 180.0, p = phiDeg * std::numbers::pi / 180.0;
  return Vec3(static_cast<float>(std::sin(t) * std::cos(p)), static_cast<float>(std::sin(t) * std::sin(p)),
              static_cast<float>(std::cos(t)));
}

// Uniform on the sphere.
inline Vec3 uniformDirection(TestRng& rng) {
  double z = 2.0 * rng.uniform() - 1.0, phi = 2.0 * std::numbers::pi * rng.uniform();
  double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Vec3(static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)),
              static_cast<float>(z));
}

inline Vec2 uniform2(TestRng& rng) {
  float a = static_cast<float>(rng.uniform()), b = static_cast<float>(rng.uniform());
  return Vec2(a < 1.0f ? a : 0.99999994f, b < 1.0f ? b : 0.99999994f);
}

inline Material diffuse(double reflectance, bool twoSided = false) {
  return Material(DiffuseMaterial(DiffuseDesc{flatSpectrum(reflectance), {}}), twoSided);
}
// A gold-like metal whose η and k vary across the lanes.
inline Material conductor(float roughness, bool twoSided = false) {
  return Material(ConductorMaterial(ConductorDesc{rampSpectrum(1.4, 0.15), rampSpectrum(1.8, 5.0), roughness}),
                  twoSided);
}
// A nearly white metal (F ≈ 0.997 at normal incidence), lanes still differing.
inline Material brightConductor(float roughness) {
  return Material(ConductorMaterial(ConductorDesc{rampSpectrum(0.05, 0.1), rampSpectrum(8.0, 10.0), roughness}),
                  false);
}
inline Material dielectric(IorDesc ior, float roughness) {
  return Material(DielectricMaterial(DielectricDesc{std::move(ior), roughness}), false);
}

}  // namespace phosphor::test
