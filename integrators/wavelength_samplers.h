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

#include "core/render/lights.h"
#include "core/scene/render_settings.h"
#include "spectral/sensor.h"
#include "spectral/wavelength_distribution.h"

namespace phosphor {

// The default ε is kDefaultCmisEpsilon (core/scene/render_settings.h).

WavelengthDistribution makeWavelengthSampler(WavelengthSampling kind, const Sensor& sensor, const LightSet& lights,
                                             double epsilon = kDefaultCmisEpsilon);

// The cmis pdf on its own (exposed for tests and the benchmark).
PiecewiseQuadraticDistribution makeCmisDistribution(const Sensor& sensor, const LightSet& lights,
                                                    double epsilon);

}  // namespace phosphor
