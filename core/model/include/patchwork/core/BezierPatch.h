#pragma once
// Tensor-product Bezier patches: the pieces a B-spline surface falls into between its knots.
// Evaluation on a piece needs no knot search and no knot differences, so it is what Newton
// iteration and subdivision run on. Nets are (du + 1) x (dv + 1), u fastest, Cartesian points
// with optional weights (rational), as in BSplineSurface.
#include "patchwork/core/BSplineSurface.h"
#include "patchwork/core/Evaluator.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <vector>

namespace core {

// A net borrowed from its owner. weights == nullptr: polynomial.
struct BezierNetView {
    int du = 0, dv = 0;
    const glm::dvec3* points = nullptr;
    const double* weights = nullptr;
    int count() const { return (du + 1) * (dv + 1); }
};

struct BezierPatch {
    int du = 0, dv = 0;
    double u0 = 0, u1 = 1, v0 = 0, v1 = 1; // its part of the surface's domain
    std::vector<glm::dvec3> points;
    std::vector<double> weights; // empty: polynomial
    BezierNetView view() const {
        return {du, dv, points.data(), weights.empty() ? nullptr : weights.data()};
    }
};

// The surface's Bezier pieces, one per non-empty knot span pair, u spans fastest: exact (knot
// insertion to full multiplicity at every interior knot, once per direction).
std::vector<BezierPatch> bezierPatches(const BSplineSurface& surface);

// Point and partials at local parameters (s, t) in [0, 1]^2 (outside: the polynomial's
// continuation). du, dv are dS/ds and dS/dt; divide by the piece's parameter lengths for the
// surface's own partials.
SurfacePoint evaluateBezier(const BezierNetView& net, double s, double t);

// de Casteljau at s (alongU) or t of the net: the lower part [0, at] and the upper part [at, 1],
// each a full net of the same degrees. Homogeneous points (x w, y w, z w, w).
void splitBezier(const glm::dvec4* net, int du, int dv, bool alongU, double at, glm::dvec4* lower,
                 glm::dvec4* upper);

} // namespace core
