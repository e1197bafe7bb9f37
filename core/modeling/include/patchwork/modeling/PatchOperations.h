#pragma once
// Operations on one or two patches. Split, join, reverse, swap and refine are exact (the same
// point set, only the representation changes); rebuild is a least-squares fit that says how far
// it strays. Impossible requests are refused with the reason (core::Error, kind Refused).
#include "patchwork/core/BSplineSurface.h"
#include "patchwork/core/Trim.h"

#include <optional>
#include <utility>
#include <vector>

namespace modeling {

// S'(u, v) = S(lo + hi - u, v) along `dir` (the domain maps onto itself); the normal flips.
core::BSplineSurface reversed(const core::BSplineSurface& surface, core::ParamDir dir);
// S'(u, v) = S(v, u); the normal flips.
core::BSplineSurface swapped(const core::BSplineSurface& surface);
// The trim loops under the same maps, each loop's direction turned back (the maps mirror the
// parameter plane), so outer loops stay counter-clockwise and holes clockwise.
std::vector<core::TrimLoop> reversedTrims(const std::vector<core::TrimLoop>& loops,
                                          core::ParamDir dir, std::pair<double, double> domain);
std::vector<core::TrimLoop> swappedTrims(const std::vector<core::TrimLoop>& loops);

// The two halves at the interior parameter t along `dir`, by knot insertion to full
// multiplicity: lower over [lo, t], upper over [t, hi], together exactly the surface.
std::pair<core::BSplineSurface, core::BSplineSurface> split(const core::BSplineSurface& surface,
                                                            core::ParamDir dir, double t);

// One patch from `a` and `b`, whose edges meet where a ends along `dir` and b begins (within
// `tolerance` of their size, weights included). The other direction is made compatible first
// (b's domain mapped onto a's, degrees raised, knots united, all exact); b's parameters along
// `dir` follow a's. The joint knot is then removed as often as the surfaces allow, so a split
// patch joins back to its original knots and points. Refused, saying why, when the edges do
// not coincide.
core::BSplineSurface join(const core::BSplineSurface& a, const core::BSplineSurface& b,
                          core::ParamDir dir, double tolerance = 1e-9);

// Joins two patches along whichever edges coincide, b reversed or swapped as needed (a keeps
// its orientation and parameters); refused when no edge of a meets an edge of b.
core::BSplineSurface joinAnyEdge(const core::BSplineSurface& a, const core::BSplineSurface& b,
                                 double tolerance = 1e-9);

// `divisions` - 1 knots inserted evenly inside every knot span along each direction (1: none).
core::BSplineSurface refined(const core::BSplineSurface& surface, int divisionsU,
                             int divisionsV);

// A polynomial surface of the given degrees and control-point counts (clamped uniform knots,
// the original's domain) fitted by least squares to the surface sampled on its domain. The
// deviation: for a polynomial original a bound (the largest control point of the difference,
// made exact by knot union and degree elevation, refined so the bound is tight), else the
// largest distance on a dense grid (`bounded` false).
struct Rebuilt {
    core::BSplineSurface surface;
    double maxDeviation = 0;
    bool bounded = false;
};
Rebuilt rebuild(const core::BSplineSurface& surface, int degreeU, int degreeV, int countU,
                int countV);

// The surface raised to `degree` along `dir` and given the knots of `knots` (by multiplicity)
// it lacks inside its domain: exact, the step every compatibility here is made of.
core::BSplineSurface conformed(core::BSplineSurface surface, core::ParamDir dir, int degree,
                               const std::vector<double>& knots);

// The two surfaces with the same degrees and knot vectors in `dir` (b's domain there mapped
// onto a's first), by exact degree elevation and knot insertion.
std::pair<core::BSplineSurface, core::BSplineSurface>
compatibleAlong(const core::BSplineSurface& a, const core::BSplineSurface& b, core::ParamDir dir);

} // namespace modeling
