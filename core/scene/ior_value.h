#pragma once
// An IOR value of a scene file (docs/scene-format.md, "Index of refraction"):
//
//   1.5                                              a constant
//   {"cauchy": [A, B]} or {"cauchy": [A, B, C]}       n = A + B/λ² + C/λ⁴, λ in µm
//   {"sellmeier": {"B": [b1, b2, b3], "C": [c1, c2, c3]}}   C in µm²
//   {"table": SPECTRUM}                              measured n(λ)
//
// Every form must give a finite n > 0 over 360–830 nm; a Sellmeier
// resonance (λ = √C_i) inside that range is an error.

#include "core/scene/params/param_set.h"
#include "core/scene/scene_description.h"
#include "core/scene/spectrum_value.h"

namespace phosphor {

IorDesc parseIor(const ParamValue& value, const SpectrumResolver& spectra);

// n(λ) of the analytic forms (λ in nm); NaN where a Sellmeier n² ≤ 0.
double evalIor(const CauchyIor& ior, double lambdaNm);
double evalIor(const SellmeierIor& ior, double lambdaNm);

}  // namespace phosphor
