#pragma once
// The wavelength samplers a render can use (DESIGN.md §2), built once per
// scene from its exact tables:
//
//   hero     p uniform on the sensor's range: hero wavelength sampling
//            (Wilkie et al. 2014), the baseline.
//   visible  p ∝ 1/cosh²(0.0072 (λ − 538)) on [360, 830] nm, scene
//            independent, as mainstream spectral renderers do.
//   cmis     p ∝ (1 − ε) [Σ_l Φ_l(λ)] S(λ) / ∫[Σ_l Φ_l] S  +  ε S(λ) / ∫S,
//            S(λ) = Σ_c s_c(λ)/∫s_c the sensor envelope, Φ_l each light's
//            exact power spectrum. Piecewise quadratic on the union of all
//            breakpoints, so exact, and sampled by exact inversion
//            (West et al. 2020, the spectral application of continuous MIS).
//
// The defensive ε keeps p > 0 wherever the sensor responds, so paths whose
// spectrum is shaped by reflectances away from the lamps' lines are still
// covered.

#include <string>

#include "core/render/lights.h"
#include "spectral/sensor.h"
#include "spectral/wavelength_distribution.h"

namespace phosphor {

// Measured with tools/measure_cmis_epsilon.sh (README, "Choosing ε"): on
// the shipped peaky scenes ε = 0.05 costs 0.2–6 % relative MSE against
// ε = 0, and ε = 1 (sensor only) is 2–160× worse; 0.05 keeps a real
// defensive share at that small price.
inline constexpr double kDefaultCmisEpsilon = 0.05;

// Throws std::runtime_error for an unknown name, listing the valid ones.
WavelengthDistribution makeWavelengthSampler(const std::string& name, const Sensor& sensor,
                                             const LightSet& lights, double epsilon = kDefaultCmisEpsilon);

// The cmis pdf on its own (exposed for tests and the benchmark).
PiecewiseQuadraticDistribution makeCmisDistribution(const Sensor& sensor, const LightSet& lights,
                                                    double epsilon);

}  // namespace phosphor
