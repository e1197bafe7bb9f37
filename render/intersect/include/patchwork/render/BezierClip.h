#pragma once
// Roots of a ray with Bezier patches by recursive subdivision (de Casteljau), best first by
// the nearest distance a box's control net allows. A box is dropped only when the convex hull
// of its net, written in the ray's frame, provably excludes the ray or the distance range;
// so no root is missed and the first box that shrinks below the tolerance holds the nearest
// one (a point within the tolerance of the ray; a Newton polish then pins its distance). The
// direct method's last resort, where Newton and the cones cannot tell; the reference
// intersector has a search of its own (src/ReferenceSearch.h), so the audit never grades
// this code against itself.
#include "patchwork/render/PlaneRay.h"

#include "patchwork/core/BSplineSurface.h"
#include "patchwork/core/Camera.h"

#include <glm/vec4.hpp>

#include <optional>
#include <vector>

namespace render {

// A Bezier patch: (du + 1) x (dv + 1) homogeneous points (x w, y w, z w, w), u fastest, over
// [u0, u1] x [v0, v1] of `surface` (clamped), which the final polish evaluates.
struct BezierNet {
    int du = 0, dv = 0;
    double u0 = 0, u1 = 1, v0 = 0, v1 = 1;
    std::vector<glm::dvec4> points;
    const core::BSplineSurface* surface = nullptr;
};

// The Bezier patches of `surface` (clamped) over the knot spans inside the region.
std::vector<BezierNet> bezierNets(const core::BSplineSurface& surface, double u0, double u1,
                                  double v0, double v1);

struct ClipHit {
    size_t net; // index into the nets searched
    double t, u, v;
    bool certain; // false: the subdivision bound was reached before the tolerance
};

// The nearest root in (tMin, tMax) over the nets (all of them, without bounding-box culling). A
// box is tested against the ray by its projected net's bounding octagon, then by the net's
// exact convex hull.
std::optional<ClipHit> nearestRoot(const std::vector<const BezierNet*>& nets, const PlaneRay& ray,
                                   double tMin, double tMax, double tolerance,
                                   size_t* boxes = nullptr);

} // namespace render
