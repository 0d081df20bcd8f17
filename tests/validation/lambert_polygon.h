#pragma once
// Reference irradiance from uniform Lambertian polygons, in double
// precision, written for the validation tests without any of Phosphor's
// geometry or sampling code.
//
// Lambert's polygon formula (J. H. Lambert, Photometria, 1760; in modern
// form e.g. J. Arvo, "Analytic Methods for Simulated Light Transport",
// PhD thesis, Yale 1995, eq. 3.1, and J. R. Howell, A Catalog of Radiation
// Heat Transfer Configuration Factors): a polygon of uniform radiance L,
// entirely in the upper hemisphere of a receiver at p with unit normal n,
// gives the irradiance
//
//   E = L/2 · | Σ_i Θ_i (n · ĝ_i) |                                      (P.1)
//
// with Θ_i the angle that edge (v_i, v_{i+1}) subtends at p and ĝ_i the unit
// normal of the plane through p and that edge (the normalised cross product
// of v_i − p and v_{i+1} − p). A polygon that straddles the receiver's
// tangent plane is first clipped to the half-space (x − p)·n ≥ 0
// (Sutherland–Hodgman); the part below sends nothing to the receiver.
// A one-sided emitter sends nothing to a receiver behind its own plane.

#include <vector>

#include "core/math.h"

namespace phosphor::validation {

using Polygon = std::vector<DVec3>;

// (P.1) for a polygon of radiance `radiance`, after clipping it to the
// receiver's upper half-space. Any winding; the polygon must be planar and
// simple (convex after clipping when it was convex before).
double polygonIrradiance(const Polygon& polygon, const DVec3& p, const DVec3& n, double radiance);

// The same, for a one-sided emitter whose front faces `emitterNormal`: zero
// when p is on or behind the emitter's plane.
double oneSidedPolygonIrradiance(const Polygon& polygon, const DVec3& emitterNormal, const DVec3& p,
                                 const DVec3& n, double radiance);

// The part of a polygon in the half-space (x − p)·n ≥ 0 (Sutherland–Hodgman
// against one plane). Empty when nothing is left.
Polygon clipToHalfSpace(const Polygon& polygon, const DVec3& p, const DVec3& n);

// The configuration factor from a differential area to a parallel
// rectangle a × b at distance c, the receiver on the normal through one of
// its corners (Howell's catalog, case B-3; Hamilton and Morgan, NACA TN
// 2836, 1952):
//   F = 1/(2π) [ X/√(1+X²) atan(Y/√(1+X²)) + Y/√(1+Y²) atan(X/√(1+Y²)) ],
//   X = a/c, Y = b/c.
double parallelRectangleCornerFactor(double a, double b, double c);

// The configuration factor from a differential area to a rectangle in a
// plane perpendicular to the receiver's, with one edge (length a) parallel
// to the receiver plane at distance c from the receiver and the other
// (length b) rising from the receiver plane, the receiver on the
// perpendicular through the end of edge a (Howell's catalog, case B-2):
//   F = 1/(2π) [ atan(a/c) − c/√(b²+c²) · atan(a/√(b²+c²)) ].
double perpendicularRectangleCornerFactor(double a, double b, double c);

// On the axis of a disk of radius r at distance h: E = π L r²/(r² + h²).
double diskOnAxisIrradiance(double r, double h, double radiance);

}  // namespace phosphor::validation
