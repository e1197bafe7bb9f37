#pragma once
// A B-spline curve on homogeneous control points (w x, w y, w z, w) and its exact edits: the
// rows and columns of a surface's net (SurfaceEdits) and curves in space (NurbsCurve) are edited
// through these.
#include "patchwork/core/KnotVector.h"

#include <glm/vec4.hpp>

#include <vector>

namespace core::detail {

struct Curve {
    int degree;
    std::vector<double> knots;
    std::vector<glm::dvec4> points; // homogeneous (w x, w y, w z, w)
    int count() const { return static_cast<int>(points.size()); }
};

// One Boehm insertion; the caller has checked that t is in the domain and the multiplicity
// stays at or below the degree.
void insertOnce(Curve& c, double t);

// The curve restricted to [a, b] within its domain, with clamped knots.
Curve extract(Curve c, double a, double b);

// Removes one occurrence of the interior knot t when the curve without it stays within
// `tolerance` (homogeneous distance) of this one (Piegl & Tiller A5.8, one removal); false and
// unchanged otherwise.
bool removeOnce(Curve& c, double t, double tolerance);

// The curve over [a, b] around its domain: its first and last spans' polynomials continued to a
// and b (clamped knots there), the interior unchanged; the same curve inside the old domain.
Curve extendClamped(Curve c, double a, double b);

// Exact elevation by one of a clamped curve (Piegl & Tiller A5.9 through blossoms).
Curve elevateClamped(const Curve& c);

} // namespace core::detail
