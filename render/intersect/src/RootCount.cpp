// Counting a piece's roots along a ray from its boundary (declared in PieceSearch.h).
//
// Seen along the ray, the piece is a map F from [0, 1]^2 to the plane, and the ray is the
// origin. When the ray's direction is off every tangent plane (the normal cone says so), F's
// Jacobian keeps one sign, so every root counts once with the same sign, and the number of
// roots is the winding number of F's boundary about the origin (the degree of F). Each edge of
// the boundary is a Bezier curve: where the origin lies outside its control points' convex
// hull, the curve winds about the origin as its chord does (both stay in that hull), so the
// winding is read from a polygon. An edge that comes too near is split by de Casteljau first.
#include "patchwork/render/PieceSearch.h"

#include "patchwork/core/BezierEvaluation.h"

#include <cmath>
#include <cstdlib>

namespace render::detail {

namespace {

// One boundary curve seen along the ray, in homogeneous form (x w, y w, w).
struct EdgeCurve {
    int count = 0;
    double x[core::bezier::kMaxOrder], y[core::bezier::kMaxOrder], w[core::bezier::kMaxOrder];
};

// True when every control point lies beyond `margin` on one side of a line through the
// origin: the chord's own line, or the one across the direction to the chord's middle.
bool clearOfOrigin(const EdgeCurve& c, double margin) {
    const int n = c.count - 1;
    const double x0 = c.x[0] / c.w[0], y0 = c.y[0] / c.w[0];
    const double xn = c.x[n] / c.w[n], yn = c.y[n] / c.w[n];
    auto clearAlong = [&](double nx, double ny) {
        const double length = std::sqrt(nx * nx + ny * ny);
        if (!(length > 0))
            return false;
        const double bound = margin * length;
        for (int k = 0; k <= n; ++k)
            if (!(nx * c.x[k] + ny * c.y[k] > bound * c.w[k])) // weights are positive
                return false;
        return true;
    };
    double nx = y0 - yn, ny = xn - x0; // across the chord, towards its side of the origin
    if (nx * x0 + ny * y0 < 0) {
        nx = -nx;
        ny = -ny;
    }
    return clearAlong(nx, ny) || clearAlong(x0 + xn, y0 + yn);
}

// The chord a -> b's crossings of the origin's rightward ray, signed (Sunday's rule; a vertex
// on the ray counts on one side only, so shared ends are never counted twice).
int crossings(double ax, double ay, double bx, double by) {
    const double left = ax * by - ay * bx; // > 0: the origin is left of a -> b
    if (ay <= 0)
        return by > 0 && left > 0 ? 1 : 0;
    return by <= 0 && left < 0 ? -1 : 0;
}

void split(const EdgeCurve& c, EdgeCurve& lo, EdgeCurve& hi) {
    const int n = c.count - 1;
    EdgeCurve t = c;
    lo.count = hi.count = c.count;
    for (int r = 0; r <= n; ++r) {
        lo.x[r] = t.x[0];
        lo.y[r] = t.y[0];
        lo.w[r] = t.w[0];
        hi.x[n - r] = t.x[n - r];
        hi.y[n - r] = t.y[n - r];
        hi.w[n - r] = t.w[n - r];
        for (int k = 0; k < n - r; ++k) {
            t.x[k] = 0.5 * (t.x[k] + t.x[k + 1]);
            t.y[k] = 0.5 * (t.y[k] + t.y[k + 1]);
            t.w[k] = 0.5 * (t.w[k] + t.w[k + 1]);
        }
    }
}

// Adds the edge's crossings to `winding`; false when some part of it stays within `margin`
// of the origin after the splits allowed.
bool addEdge(const EdgeCurve& c, double margin, int splits, int& winding) {
    if (clearOfOrigin(c, margin)) {
        const int n = c.count - 1;
        winding += crossings(c.x[0] / c.w[0], c.y[0] / c.w[0], c.x[n] / c.w[n], c.y[n] / c.w[n]);
        return true;
    }
    if (splits == kMaxEdgeSplits)
        return false;
    EdgeCurve lo, hi;
    split(c, lo, hi);
    return addEdge(lo, margin, splits + 1, winding) && addEdge(hi, margin, splits + 1, winding);
}

} // namespace

int rootCountByWinding(const PatchPiece& piece, const double* x, const double* y, int stride,
                       const glm::dvec3& direction, double tolerance) {
    if (!countsByWinding(piece) || !piece.singleRootFor(direction))
        return -1;
    const double* weights = piece.net.weights;
    int winding = 0;
    for (const BoundaryEdge& e : boundaryEdges(piece.net.du + 1, piece.net.dv + 1)) {
        EdgeCurve c;
        c.count = e.count;
        for (int k = 0; k < e.count; ++k) {
            const int index = e.first + k * e.step;
            const double w = weights ? weights[index] : 1.0;
            c.x[k] = x[index * stride] * w;
            c.y[k] = y[index * stride] * w;
            c.w[k] = w;
        }
        if (!addEdge(c, tolerance, 0, winding))
            return -1;
    }
    return std::abs(winding);
}

} // namespace render::detail
