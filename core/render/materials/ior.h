#pragma once
// The index of refraction n(λ) of a dielectric, built from its scene
// description (IorDesc in core/scene/scene_description.h): a constant, Cauchy
// n = A + B/λ² + C/λ⁴, Sellmeier n² = 1 + Σ B_i λ²/(λ² − C_i) (both with λ in
// µm, C_i in µm²), or a measured table n(λ) with λ in nm.
//
// Contract:
//   - The constructor validates: n(λ) must be finite and ≥ 1 for every λ in
//     [360, 830] nm (parameter_checks.h), a table must cover that range, and a
//     Sellmeier pole (λ² = C_i) inside it is an error. Violations throw
//     std::invalid_argument with a one-line message. The check is exact for a
//     constant, a table (piecewise linear: its breakpoints and the range ends)
//     and Cauchy (a quadratic in 1/λ²: the ends and the vertex); Sellmeier is
//     checked at the range ends and every 0.5 nm between them.
//   - eval(λ) returns n at λ nm. λ outside [360, 830] is clamped to the range
//     (where n was validated). No allocation; safe to call concurrently.
//   - dispersive() is false only when n cannot vary with λ: the constant, and
//     the degenerate forms that reduce to one (Cauchy with B = C = 0,
//     Sellmeier with every B_i = 0, a table whose values are all equal).

#include <variant>

#include "core/scene/scene_description.h"

namespace phosphor {

class Ior {
 public:
  explicit Ior(const IorDesc& desc);

  double eval(double lambdaNm) const;
  bool dispersive() const { return dispersive_; }

 private:
  IorDesc desc_;
  bool dispersive_ = false;
};

}  // namespace phosphor
