#pragma once
// Ray / patch-piece intersection by Newton iteration on the ray written as two planes:
// F(u,v) = (N1.S(u,v) + d1, N2.S(u,v) + d2) = 0, stepping by the inverse 2x2 Jacobian from the
// piece's (u,v) centre.
#include "patchwork/render/PatchPieces.h"
#include "patchwork/render/PlaneRay.h"

#include "patchwork/core/Camera.h"
#include "patchwork/core/Evaluator.h"

#include <cmath>

namespace render {

struct NewtonSettings {
    double tolerance = 1e-9; // |F| in world units
    int maxIterations = 7;
    double pieceMargin = 1e-7; // accept hits this fraction of the piece size outside it
    bool anyHit = false;       // shadow rays: any root in range will do, not the nearest
    // A ray leaving a patch's surface: a piece it is proved not to meet is not searched
    // further (set per ray; the packet search keeps it per lane instead). patchIndex: the
    // patch searched, whose pieces are split at the exit's (u, v) when it leaves this one.
    const SurfaceExit* exit = nullptr;
    int patchIndex = -1;
};

struct NewtonResult {
    bool hit = false;
    bool culled = false;       // the ray misses the piece's convex hull: no Newton was needed
    bool converged = false;    // found a root inside the piece (hit tells whether t is in range)
    bool failed = false;       // did not converge (diverged, left the domain, singular, too long)
    int iterations = 0;        // surface evaluations spent
    double closest = INFINITY; // smallest |F| seen: how near the surface the ray passed
    double t = 0, u = 0, v = 0;
    core::SurfacePoint point{}; // at (u, v), partials included, for shading
};

// One Newton run from (u, v); a converged root counts only inside the piece (with the margin).
NewtonResult newtonFrom(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                        const PatchPiece& piece, const PlaneRay& ray, double tMin, double tMax,
                        const NewtonSettings& settings, double u, double v);

// The nearest root inside the piece: Newton from the centre, then (when that fails, lands
// outside the piece or meets the surface at a grazing angle, where a nearer second root may
// hide) from the centres of the piece's quarters. Rays that miss the piece's convex hull are
// rejected without iterating.
NewtonResult intersectPiece(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                            const PatchPiece& piece, const PlaneRay& ray, double tMin, double tMax,
                            const NewtonSettings& settings);

} // namespace render
