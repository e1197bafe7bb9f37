#pragma once
// The reference intersector's own root search, written apart from the direct method's (which
// has BezierClip, its pieces, cones and Newton): it uses only core (Bezier pieces, de Casteljau,
// the de Boor evaluator), so where the direct method falls back on subdivision the audit still
// grades it against code it does not share.
//
// A piece's net is written in an orthonormal frame of the ray (two axes across it, one along),
// homogeneous; by the convex hull property (weights > 0) the piece's points lie in the box of
// its net's points, so a box whose cross-section misses the ray's axis, or whose depth range
// misses (tMin, tMax), holds no root. Boxes are split in halves by de Casteljau, nearest depth
// first; the first box smaller than the tolerance in all three holds the nearest root.
#include "patchwork/core/BSplineSurface.h"
#include "patchwork/core/Bounds.h"
#include "patchwork/core/Camera.h"

#include <glm/vec4.hpp>

#include <optional>
#include <vector>

namespace render::reference {

// One Bezier piece of a (clamped) patch: (du + 1) x (dv + 1) homogeneous points, u fastest,
// over [u0, u1] x [v0, v1] of `surface`.
struct Piece {
    int patch = -1;
    int du = 0, dv = 0;
    double u0 = 0, u1 = 1, v0 = 0, v1 = 1;
    std::vector<glm::dvec4> net; // (x w, y w, z w, w)
    core::Bounds bounds;
    const core::BSplineSurface* surface = nullptr;
};

// The surface's pieces (core::bezierPatches), pointing at `surface`.
std::vector<Piece> piecesOf(const core::BSplineSurface& surface, int patch);

struct Root {
    size_t piece; // index into the pieces searched
    double t, u, v;
    bool certain; // false: the split bound was reached before the tolerance
};

// The nearest root of the ray in (tMin, tMax) over `pieces`, to `tolerance` (world units).
std::optional<Root> nearestRoot(const std::vector<const Piece*>& pieces, const core::Ray& ray,
                                double tMin, double tMax, double tolerance, size_t* boxes);

} // namespace render::reference
