#pragma once
// Fresnel reflectance of a smooth interface for unpolarised light, exact
// (the average of the s and p power reflectances from the Fresnel equations;
// Born & Wolf, Principles of Optics, §1.5.2 and §14.2). Double precision,
// pure functions, no allocation.

namespace phosphor {

// Dielectric interface. eta = n_inside / n_outside, where "outside" is the
// side the normal points into. cosThetaI = cos of the angle between the
// incident direction (pointing away from the surface) and the normal; its
// sign says the side: > 0 incident from outside (relative IOR eta), < 0 from
// inside (relative IOR 1/eta, with |cosThetaI|). Returns R in [0, 1]; 1 under
// total internal reflection. At normal incidence R = ((η−1)/(η+1))².
// Requires eta > 0 and |cosThetaI| ≤ 1 (values beyond are clamped).
double fresnelDielectric(double cosThetaI, double eta);

// Conductor (absorbing medium) with complex relative IOR η + i k, k ≥ 0,
// η > 0, light incident from the dielectric side at cos θ_i = cosThetaI in
// (0, 1]. Exact: with n = η + i k and w = √(n² − sin²θ_i) (principal root),
// r_s = (cos θ_i − w)/(cos θ_i + w), r_p = (n² cos θ_i − w)/(n² cos θ_i + w),
// R = (|r_s|² + |r_p|²)/2. At normal incidence R = ((η−1)² + k²)/((η+1)² + k²).
// cosThetaI ≤ 0 (grazing or below) returns 1, the grazing limit.
double fresnelConductor(double cosThetaI, double eta, double k);

}  // namespace phosphor
