#pragma once
// Small scenes built in code for the render tests, each with a closed-form
// answer, and a helper that renders one and collects per-pixel estimates.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/render/scene.h"
#include "core/scene/scene_description.h"
#include "integrators/path/path_integrator.h"
#include "spectral/data_directory.h"
#include "spectral/spectrum_catalog.h"
#include "support/builtin_catalog.h"
#include "support/z_test.h"

namespace phosphor::test {

inline const SpectrumCatalog& catalog() { return builtinCatalog(); }

inline SceneDescription emptyScene(int size, Vec3 position, Vec3 lookAt, float fov) {
  SceneDescription d;
  d.file = "test-scene";
  d.camera.position = position;
  d.camera.lookAt = lookAt;
  d.camera.up = std::abs(glm::normalize(lookAt - position).y) > 0.9f ? Vec3(0, 0, 1) : Vec3(0, 1, 0);
  d.camera.fovDeg = fov;
  d.camera.width = d.camera.height = size;
  d.sensor = catalog().loadSensor("CIE1931-2");
  return d;
}

inline MaterialDesc diffuse(const std::string& name, SpectrumTable reflectance) {
  MaterialDesc m;
  m.name = name;
  m.model = DiffuseDesc{std::move(reflectance), std::nullopt};
  return m;
}

inline EmissionDesc emission(SpectrumTable s, EmissionUnit unit, double amount) {
  EmissionDesc e;
  e.spectrum = std::move(s);
  e.unit = unit;
  e.amount = amount;
  return e;
}

// Schott N-BK7 by its Sellmeier coefficients (Schott data sheet), smooth
// or rough: dispersive glass.
inline MaterialDesc bk7Glass(const std::string& name, float roughness) {
  MaterialDesc glass;
  glass.name = name;
  SellmeierIor bk7;
  bk7.b = {1.03961212, 0.231792344, 1.01046945};
  bk7.c = {0.00600069867, 0.0200179144, 103.560653};
  DielectricDesc dielectric;
  dielectric.ior = bk7;
  dielectric.roughness = roughness;
  glass.model = dielectric;
  return glass;
}

// The furnace: a closed unit sphere, seen from inside (its inside is the
// front), emitting `scale` × `spectrum` radiance and reflecting diffusely
// with `albedo`. Radiance is L_e / (1 − a) everywhere inside.
inline SceneDescription furnaceScene(const SpectrumTable& spectrum, double albedo, double scale) {
  SceneDescription d = emptyScene(16, Vec3(0.1f, -0.2f, 0.05f), Vec3(0.3f, 0.1f, 1.0f), 90.0f);
  d.materials.push_back(diffuse("grey", SpectrumTable::constant(albedo, 300, 900, "albedo")));
  ShapeDesc sphere;
  sphere.geometry = SphereShape{1.0f};
  sphere.material = 0;
  sphere.flipNormals = true;
  sphere.emission = emission(spectrum, EmissionUnit::kRadiometric, scale);
  d.shapes.push_back(sphere);
  return d;
}

// Renders with the hero sampler and returns the film.
inline Film render(const SceneDescription& d, int spp, int maxDepth = 64, std::uint32_t seed = 1) {
  Scene scene(d, catalog());
  WavelengthDistribution hero{UniformWavelengths(scene.sensor().minLambda(), scene.sensor().maxLambda())};
  PathRenderOptions o;
  o.budget.samplesPerPixel = spp;
  o.path.maxDepth = maxDepth;
  o.seed = seed;
  return renderPathTraced(scene, hero, o).film;
}

// Channel c of every pixel in [x0, x1) × [y0, y1).
inline std::vector<double> pixels(const Film& f, std::size_t c, int x0, int y0, int x1, int y1) {
  std::vector<double> v;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) v.push_back(f.mean(x, y, c));
  return v;
}
inline std::vector<double> pixels(const Film& f, std::size_t c) { return pixels(f, c, 0, 0, f.width(), f.height()); }

// Two independent renders A and B of one scene give, per pixel p,
// d_p = A_p − B_p with E[d_p] = 0 if both estimators are unbiased, whatever
// the pixel's value; the d_p are independent across pixels, so the mean of d
// over a region divided by its standard error is a z statistic. Four regions
// × the channels × the pairs a test compares; |z| < kComparisonZ each.
inline constexpr double kComparisonZ = 4.5;

inline void expectSameExpectation(const Film& a, const Film& b, const std::string& what) {
  int hw = a.width() / 2, hh = a.height() / 2;
  for (int region = 0; region < 4; ++region) {
    int x0 = (region % 2) * hw, y0 = (region / 2) * hh;
    for (std::size_t c = 0; c < a.channelCount(); ++c) {
      MeanEstimate d;
      for (int y = y0; y < y0 + hh; ++y)
        for (int x = x0; x < x0 + hw; ++x) d.add(a.mean(x, y, c) - b.mean(x, y, c));
      EXPECT_LT(std::abs(zScore(d, 0.0)), kComparisonZ)
          << what << ", region " << region << ", channel " << a.channels()[c] << ": " << describe(d, 0.0);
    }
  }
}

}  // namespace phosphor::test
