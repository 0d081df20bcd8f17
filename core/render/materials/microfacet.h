#pragma once
// The isotropic GGX (Trowbridge–Reitz) microfacet distribution with Smith
// masking-shadowing, and sampling of its visible normals. Local frame,
// z = macro-surface normal, double precision, no allocation.
//
// Roughness: α is the roughness given in the scene (DielectricDesc and
// ConductorDesc roughness IS α, not α²), clamped below to kMinAlpha for
// numerical stability. Roughness 0 never reaches this class: the materials
// treat it as a smooth (delta) interface.
//
// Formulas (m a unit microfacet normal with m.z > 0, w a unit direction):
//   D(m)   = 1 / (π α² ((m.x² + m.y²)/α² + m.z²)²)            ∫ D(m) m.z dω_m = 1
//            (Walter et al. 2007, eq. 33; Trowbridge & Reitz 1975)
//   Λ(w)   = (√(1 + α² tan²θ_w) − 1) / 2, using |cos θ_w|      (Walter et al. 2007, eq. 34 form)
//   G1(w)  = 1 / (1 + Λ(w))
//   G2     height-correlated Smith (Heitz 2014, "Understanding the Masking-
//          Shadowing Function in Microfacet-Based BRDFs", JCGT 3(2), §6):
//          with u the height CDF of the visible point, G1(w | u) = u^Λ(w) from
//          above and (1 − u)^Λ(w) from below, so
//            reflection   (wo, wi same side):  ∫₀¹ u^Λo u^Λi du      = 1 / (1 + Λo + Λi)
//            transmission (opposite sides):    ∫₀¹ u^Λo (1 − u)^Λi du = B(1 + Λo, 1 + Λi)
//          (B is Euler's beta function). Both are symmetric in wo and wi.
//          The callers check the microfacet side conditions (w·m vs. w.z).
//   Visible normals (Heitz 2018, "Sampling the GGX Distribution of Visible
//   Normals", JCGT 7(4)): for wo.z > 0, m is drawn with density
//     D_wo(m) = G1(wo) max(0, wo·m) D(m) / wo.z,   ∫ D_wo(m) dω_m = 1.

#include "core/math.h"

namespace phosphor {

class GgxDistribution {
 public:
  static constexpr double kMinAlpha = 1e-4;

  explicit GgxDistribution(double alpha);
  double alpha() const { return alpha_; }

  // D(m); 0 for m.z ≤ 0.
  double d(const DVec3& m) const;
  // Smith Λ(w) on either side (uses |w.z|); +∞ at the horizon.
  double smithLambda(const DVec3& w) const;
  double g1(const DVec3& w) const;
  double g2Reflection(const DVec3& wo, const DVec3& wi) const;
  double g2Transmission(const DVec3& wo, const DVec3& wi) const;

  // A visible normal for wo (wo.z > 0) from u1, u2 in [0, 1).
  DVec3 sampleVisible(const DVec3& wo, double u1, double u2) const;
  // D_wo(m), the solid-angle density of sampleVisible (wo.z > 0).
  double pdfVisible(const DVec3& wo, const DVec3& m) const;

 private:
  double alpha_;
};

}  // namespace phosphor
