#pragma once
// Surfaces built from curves, exact where the mathematics allows (every tool here is exact):
// the result's points lie on the ideal surface to rounding. Impossible inputs are refused with
// the reason (core::Error, kind Refused).
#include "patchwork/core/BSplineSurface.h"
#include "patchwork/core/NurbsCurve.h"

#include <glm/vec3.hpp>

#include <vector>

namespace modeling {

// The curves over [0, 1] with one degree (the highest, by exact elevation) and one knot vector
// (the union, by exact insertion): what ruled, loft and Coons need of their inputs.
std::vector<core::NurbsCurve> makeCompatible(const std::vector<core::NurbsCurve>& curves);

// u along the curve, v along `direction` (degree 1): S(u, v) = C(u) + v d.
core::BSplineSurface extrude(const core::NurbsCurve& curve, glm::dvec3 direction);

// The profile turned about the axis (through `axisPoint` along `axisDirection`) by `angle`
// radians (0 < angle <= 2 pi), right-handed: u around the axis (rational quadratic arcs, at
// most 90 degrees each), v along the profile. A line makes an exact cone or cylinder, a circle
// an exact torus or sphere.
core::BSplineSurface revolve(const core::NurbsCurve& profile, glm::dvec3 axisPoint,
                             glm::dvec3 axisDirection, double angle);

// The ruled surface between two curves: S(u, v) = (1 - v) A(u) + v B(u) (in homogeneous
// coordinates for rational curves), u over [0, 1].
core::BSplineSurface ruled(const core::NurbsCurve& a, const core::NurbsCurve& b);

// Skinning: a surface through two or more section curves (made compatible), interpolating them
// exactly at v_k (averaged chord lengths of the control points) with degree min(degreeV, K - 1)
// in v. Rational sections are interpolated in homogeneous coordinates; refused when that would
// make a weight non-positive.
struct Loft {
    core::BSplineSurface surface;
    std::vector<double> sectionV; // S(u, sectionV[k]) is section k (over u in [0, 1])
};
Loft loft(const std::vector<core::NurbsCurve>& sections, int degreeV = 3);

// The bilinearly blended Coons patch of four boundary curves: S(u, 0) = bottom(u),
// S(u, 1) = top(u), S(0, v) = left(v), S(1, v) = right(v), corners shared within 1e-9 of the
// size. Polynomial curves only (a rational Coons patch is not a NURBS of this form).
core::BSplineSurface coons(const core::NurbsCurve& bottom, const core::NurbsCurve& top,
                           const core::NurbsCurve& left, const core::NurbsCurve& right);

// The profile swept along the rail with a frame that does not twist (rotation-minimising, by
// double reflection: Wang, Juttler, Zheng and Liu 2008): `sections` copies of the profile, each
// moved rigidly (so each is exactly the profile), placed along the rail and lofted. The profile
// is taken as it lies relative to the rail's start. Not exact in general, so the result carries
// its deviation: the largest distance, over a dense set of rail and profile parameters, between
// the ideal swept point and the surface at the matching parameters (an upper bound of how far
// the ideal sweep's points lie from the surface there). 0 sections: 4 per rail span, at least 5.
struct Sweep {
    core::BSplineSurface surface;
    double maxDeviation = 0;
    int sections = 0;
};
Sweep sweep(const core::NurbsCurve& profile, const core::NurbsCurve& rail, int sections = 0);

} // namespace modeling
