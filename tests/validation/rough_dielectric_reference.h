#pragma once
// The irradiance transmitted through a rough dielectric interface, by a
// double-precision numerical integral of the microfacet BTDF written here
// from the literature (none of Phosphor's BSDF code):
//
//   B. Walter, S. R. Marschner, H. Li, K. E. Torrance, "Microfacet Models
//   for Refraction through Rough Surfaces", EGSR 2007: the BTDF (eq. 21),
//   the Jacobian of the refracted half vector (eq. 17), the GGX distribution
//   (eq. 33) and the exact unpolarised Fresnel term (eq. 22);
//   E. Heitz, "Understanding the Masking-Shadowing Function in Microfacet-
//   Based BRDFs", JCGT 3(2), 2014: the height-correlated Smith G2 for
//   transmission, G2 = B(1 + Λ(i), 1 + Λ(o)), with GGX's
//   Λ(w) = (√(1 + α² tan²θ_w) − 1)/2.
//
// The configuration: a uniform Lambertian lamp of radiance L filling the
// whole hemisphere on one side of a planar interface (relative index
// η = n_receiver / n_lamp), a receiver on the other side facing it. The
// radiance reaching the receiver from direction o is
//   L_o(o) = L ∫ f_t(i, o) |i·n| dω_i,
// and the irradiance E = ∫ L_o(o) |o·n| dω_o. Substituting the microfacet
// normal h for o (dω_o = dω_h / |∂ω_h/∂ω_o|, eq. 17) cancels the BTDF's
// η_o² and denominator:
//
//   E / L = ∫_{i·n>0} dω_i ∫_{h·n>0} dω_h  D(h) (i·h)⁺ (1 − F(i·h)) G2(i, o(i, h))      (R.1)
//
// over the h whose refracted direction o leaves on the receiver's side
// (no total internal reflection, o·n < 0). A smooth interface gives
// E/L = ∫ (1 − F(i·n)) |i·n| dω_i: the transmitted flux. Azimuthal symmetry
// fixes i's azimuth; h is parametrised by GGX's cumulative distribution
// (D(h) cos θ_h dω_h = du dφ/2π) with u = 1 − (1 − t)², which removes the
// 1/cos θ_h singularity at the horizon; Gauss–Legendre in cos θ_i, t and φ.
// Every boundary of the domain is a kink of a continuous integrand (G2 → 0
// at grazing o, F → 1 at total internal reflection), so the rule converges
// as n⁻²: the tests check convergence and reciprocity.

namespace phosphor::validation {

enum class MaskingShadowing { kHeightCorrelated, kSeparable };

struct RoughTransmission {
  double alpha = 0.3;  // GGX α
  double eta = 1.5;    // n on the receiver's side / n on the lamp's side
  MaskingShadowing g2 = MaskingShadowing::kHeightCorrelated;
  int nodes = 96;      // Gauss–Legendre nodes per dimension (φ gets twice as many)
};

// E / L of (R.1).
double transmittedIrradianceOverRadiance(const RoughTransmission& t);

// The exact unpolarised Fresnel reflectance at cos θ_i = c > 0 for a
// relative index η = n_t / n_i (Walter et al. eq. 22); 1 at total internal
// reflection.
double fresnelDielectric(double c, double eta);

// E / L for a smooth interface: 2π ∫₀¹ (1 − F(μ)) μ dμ.
double smoothTransmittedIrradianceOverRadiance(double eta);

}  // namespace phosphor::validation
