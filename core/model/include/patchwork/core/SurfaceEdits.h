#pragma once
// Exact edits: the surface after each is the same point set with the same parametrisation
// (up to rounding); only its representation changes.
#include "patchwork/core/BSplineSurface.h"
#include "patchwork/core/Error.h"


namespace core {

// An edit impossible for the given surface throws core::Error of kind Refused (the reason is
// for the user).

// Boehm knot insertion of `t` `times` times along `dir`. Refused when t lies outside the domain
// or the resulting multiplicity would exceed the degree.
BSplineSurface insertKnot(const BSplineSurface& surface, ParamDir dir, double t, int times = 1);

// Removes the interior knot t along `dir` as many times (up to `times`) as the surface allows
// without moving more than `tolerance` (in homogeneous coordinates, every row checked): the
// inverse of insertKnot, so a split and rejoined patch gets its knots back. The count removed
// is returned beside the surface (0: none, the surface unchanged).
struct KnotRemoval {
    BSplineSurface surface;
    int removed = 0;
};
KnotRemoval removeKnot(const BSplineSurface& surface, ParamDir dir, double t, int times,
                       double tolerance);

// Exact degree elevation by one along `dir` (Piegl & Tiller A5.9). An unclamped knot vector is
// first clamped to the domain, so the result is clamped along `dir`. Refused at kMaxDegree.
BSplineSurface elevateDegree(const BSplineSurface& surface, ParamDir dir);

// The control net of the piece over [u0,u1] x [v0,v1] (inside the domain, non-empty), with
// clamped knots: by the convex hull property its control points bound that piece.
BSplineSurface extractRegion(const BSplineSurface& surface, double u0, double u1, double v0,
                             double v1);

// The surface over a larger rectangle [u0,u1] x [v0,v1] (it must contain the domain): the
// first and last spans' polynomials continued outwards (exact: the same surface inside the old
// domain), clamped knots. For trims a file gives slightly outside the domain (real CAD files
// overshoot by 1e-6 to 1e-4 of it): the trim stays as written and the surface is the one the
// file's own would be if it went on. A conic's arc continued stays on the conic.
BSplineSurface extendedDomain(const BSplineSurface& surface, double u0, double u1, double v0,
                              double v1);

// The same surface with clamped knot vectors in both directions (extractRegion of the domain).
BSplineSurface clamped(const BSplineSurface& surface);

} // namespace core
