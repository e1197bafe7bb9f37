#pragma once
// The direct method's per-piece building blocks, shared by the single-ray search
// (NewtonIntersector.cpp) and the packet kernel (PacketNewton.cpp): the same arithmetic in
// both, so a ray gets the same answer whichever way it is traced.
#include "patchwork/render/NewtonIntersector.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <array>
#include <vector>

namespace render::detail {

// The piece's own Bezier net serves Newton when the fast evaluator is chosen: no knot search,
// local parameters; the basis-function evaluator runs on the whole surface, as the reference.
inline bool usesNet(const PatchPiece& piece, core::EvaluatorKind evaluator) {
    return piece.hasNet() && evaluator == core::EvaluatorKind::DeBoor;
}

// Fresh results to copy from: a NewtonResult built in place (or copied from a constant the
// compiler can see) is zeroed by `rep stos`, which cost more than the packet kernels around
// it; these live in NewtonIntersector.cpp, so a copy is a few vector moves.
extern const NewtonResult kFreshResult;
extern const NewtonResult kCulledResult;

// F = (f1, f2), the signed distances of S from the ray's two planes, and its Jacobian with
// respect to the parameters Newton runs in: the piece's local (s, t) on its net, the
// surface's (u, v) otherwise.
struct Residual {
    double f1, f2, j11, j12, j21, j22;
};

// Where a Newton run may go: iterates stay in [lo, hi]; a singular step moves 0.1 of `size`
// towards `middle`.
struct NewtonBox {
    double lo[2], hi[2], middle[2], size[2];
    static NewtonBox local() { return {{0, 0}, {1, 1}, {0.5, 0.5}, {1, 1}}; }
};

// One Newton run's state and step: from the residual at (u, v), move (u, v), or stop at a root
// or a failure. Errors are compared squared and the step takes one division, so the packet
// kernel (which repeats these operations lane by lane) stays cheap.
class NewtonStepper {
public:
    enum class Outcome { Continue, Root, Failed };
    NewtonStepper(const NewtonBox& box, double u, double v) : u(u), v(v), m_box(box) {}
    Outcome step(const Residual& r, const NewtonSettings& settings, NewtonResult& result);
    double u, v;

private:
    NewtonBox m_box;
    double m_closestSquared = INFINITY;
    double m_previousSquared = INFINITY;
    bool m_perturbed = false;
    bool m_wasOutside = false;
};

// A root at (result.u, result.v) counts for the piece only inside it (with the margin); then
// its distance and whether it is in range.
void finishRoot(const PatchPiece& piece, const PlaneRay& ray, double tMin, double tMax,
                const NewtonSettings& settings, NewtonResult& result);

// The root found on the piece's net at its local (s, t): (u, v), the point and partials from
// the 3D net, then finishRoot.
void finishOnNet(const PatchPiece& piece, const PlaneRay& ray, double tMin, double tMax,
                 const NewtonSettings& settings, double s, double t, NewtonResult& result);

// The piece's net seen along the ray: (f1, f2) of each control point. Newton runs on it in
// two dimensions (the projection is affine, so it commutes with the rational combination),
// and the hull test reads it.
struct ProjectedNet {
    static constexpr int kInline = 64;
    glm::dvec2 inlinePoints[kInline];
    std::vector<glm::dvec2> more;
    const glm::dvec2* points = inlinePoints;
    ProjectedNet(const ProjectedNet&) = delete;
    // From points already projected, `stride` doubles apart in x and y.
    ProjectedNet(int count, const double* x, const double* y, int stride) {
        glm::dvec2* out = inlinePoints;
        if (count > kInline) {
            more.resize(size_t(count));
            out = more.data();
            points = out;
        }
        for (int k = 0; k < count; ++k)
            out[k] = {x[k * stride], y[k * stride]};
    }
    ProjectedNet(const PatchPiece& piece, const PlaneRay& ray) {
        glm::dvec2* out = inlinePoints;
        if (piece.hullSize > kInline) {
            more.resize(size_t(piece.hullSize));
            out = more.data();
            points = out;
        }
        for (int k = 0; k < piece.hullSize; ++k)
            out[k] = {glm::dot(ray.n1, piece.hull[k]) + ray.d1,
                      glm::dot(ray.n2, piece.hull[k]) + ray.d2};
    }
};

// True when the ray's part in (tMin, tMax) misses the piece's box or its slab (both grown by
// the tolerance, so rounding cannot drop a root).
bool missesBoxOrSlab(const PatchPiece& piece, const PlaneRay& ray, double tMin, double tMax,
                     double tolerance);

// True when the convex hull of the control net, seen along the ray, leaves the ray out: then
// so does the surface piece.
bool missesHull(int count, const glm::dvec2* projected, double tolerance);

// How many roots the piece holds along the ray, counted by the winding of its boundary about
// the ray (RootCount.cpp): exact when the normal cone keeps the ray off every tangent plane of
// the piece. -1 when that cannot be told: no net, a cone too wide, or the boundary within
// `tolerance` of the ray. x[k * stride], y[k * stride]: control point k seen along the ray.
int rootCountByWinding(const PatchPiece& piece, const double* x, const double* y, int stride,
                       const glm::dvec3& direction, double tolerance);
// What the count needs, shared by the scalar count and its SIMD kernel: the hull is the
// piece's own Bezier net; the boundary once round, (0, 0) -> (1, 0) -> (1, 1) -> (0, 1), as
// four edges (control point `first`, then every `step`-th, `count` of them); an edge still
// within the tolerance of the ray after this many halvings gives no count.
inline bool countsByWinding(const PatchPiece& piece) {
    return piece.hasNet() && piece.hull == piece.net.points;
}
struct BoundaryEdge {
    int first, step, count;
};
inline std::array<BoundaryEdge, 4> boundaryEdges(int nu, int nv) {
    return {{{0, 1, nu}, {nu - 1, nu, nv}, {nu * nv - 1, -1, nu}, {nu * (nv - 1), -nu, nv}}};
}
inline constexpr int kMaxEdgeSplits = 3;

// The parallelogram of a net's corners that startingPoint maps through (the corners are on
// the surface): its centre, half-diagonals e1 (along s) and e2 (along t), their Gram matrix
// (a b; b c) and its determinant; degenerate when the corners span no parallelogram. The
// piece must have a net.
struct StartFrame {
    glm::dvec3 e1, e2, centre;
    double a, b, c, det;
    bool degenerate;
};
StartFrame startFrame(const PatchPiece& piece);

// Where Newton starts on the piece, in its local [0, 1]^2: where the ray meets the slab's
// middle plane, mapped through the parallelogram of the net's corners (the corners are on the
// surface). The centre when the ray runs along the plane or the corners are degenerate.
glm::dvec2 startingPoint(const PatchPiece& piece, const PlaneRay& ray);

// (u, v) of the surface in the piece's local parameters, where its net runs over [0, 1]^2.
inline glm::dvec2 localParameters(const PatchPiece& piece, double u, double v) {
    return {(u - piece.u0) / (piece.u1 - piece.u0), (v - piece.v0) / (piece.v1 - piece.v0)};
}

// A hit in range is the piece's nearest root when the ray before it cannot meet the piece: the
// piece lies behind the hit's tangent plane as the ray comes (PatchPiece::liesBelow along the
// ray backwards, the net split at the hit), as on a surface bulging towards the viewer. Roots
// within 4 tolerance / rise before it are not told apart (the same point to the tolerance),
// and rays within kMinRise of grazing are not tried.
bool nearestByTangentPlane(const PatchPiece& piece, const PlaneRay& ray,
                           const NewtonSettings& settings, const NewtonResult& r);

// A root settles the piece when the piece cannot hold a second one along this ray (its normal
// cone keeps the ray off every tangent plane): then it is the nearest, and when it lies outside
// (tMin, tMax) there is none inside. A hit also settles it when nearestByTangentPlane proves it
// the nearest. For shadow rays any root in range settles it.
inline bool settles(const PatchPiece& piece, const PlaneRay& ray, const NewtonSettings& settings,
                    const NewtonResult& r) {
    return (r.hit && settings.anyHit) || (r.converged && piece.singleRootFor(ray.direction)) ||
           (r.hit && nearestByTangentPlane(piece, ray, settings, r));
}

// A ray leaving a surface (exit non-null) cannot meet a piece beyond tMin that lies below the
// plane it leaves across: nothing more to search. The piece is split at H: the exit's (u, v)
// on the patch it leaves, elsewhere where the first run converged (most often H met again on
// the edge a neighbour shares), else at its middle.
inline bool provedBelow(const PatchPiece& piece, const PlaneRay& ray, double tMin,
                        const SurfaceExit* exit, int patchIndex, const NewtonResult& first) {
    if (!exit)
        return false;
    double u = 0.5 * (piece.u0 + piece.u1), v = 0.5 * (piece.v0 + piece.v1);
    if (exit->patchIndex == patchIndex) {
        u = exit->u;
        v = exit->v;
    } else if (first.converged) {
        u = first.u;
        v = first.v;
    }
    const glm::dvec2 split = localParameters(piece, u, v);
    return piece.liesBelow(ray.origin, ray.direction, tMin, exit->side, split.x, split.y);
}

// After a first run on a net that found no root and did not settle the piece, the hull test
// decides whether the rest of the search is needed.
inline bool needsHullTest(const PatchPiece& piece, const PlaneRay& ray,
                          const NewtonSettings& settings, const NewtonResult& first) {
    return piece.hullSize > 0 && !first.converged && !settles(piece, ray, settings, first);
}
// For a first run that needs the hull test: the ray misses the piece. Where the normal cone
// holds, the boundary's winding proves it (also for rays through the hull beside the
// surface, which the hull test lets through); elsewhere, or where the boundary passes too near
// the ray, the hull test decides.
inline bool missesAfterFirstRun(const PatchPiece& piece, const ProjectedNet& projected,
                                const PlaneRay& ray, double tolerance) {
    const int roots = rootCountByWinding(piece, &projected.points[0].x, &projected.points[0].y, 2,
                                         ray.direction, tolerance);
    return roots == 0 || (roots < 0 && missesHull(piece.hullSize, projected.points, tolerance));
}
// The piece missed after the first run: culled, the run's evaluations counted.
inline NewtonResult culledAfter(const NewtonResult& first) {
    NewtonResult r = kCulledResult;
    r.iterations = first.iterations;
    return r;
}

// Newton from `start` (the piece's local parameters) on its net or, with the basis-function
// evaluator or no net, on the whole surface.
NewtonResult newtonOnPiece(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                           const PatchPiece& piece, const ProjectedNet& projected,
                           const PlaneRay& ray, double tMin, double tMax,
                           const NewtonSettings& settings, glm::dvec2 start);

// The rest of the search once the first run (from startingPoint) gave `first`: settled by it,
// or the quarters, or restarts and subdivision at the last level.
NewtonResult searchAfter(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                         const PatchPiece& piece, const ProjectedNet& projected,
                         const PlaneRay& ray, double tMin, double tMax,
                         const NewtonSettings& settings, const NewtonResult& first);

} // namespace render::detail
