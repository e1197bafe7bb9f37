#pragma once
// The truth the direct method is measured against: an intersector that shares no code with the
// renderer's search (its pieces, cones, Newton, packets, and BezierClip, the direct method's
// last resort), only core's model. Every patch is cut into its Bezier pieces (exact knot
// insertion); for a ray, each piece's control net is written in an orthonormal frame of the
// ray (homogeneous for rational pieces) and halved by de Casteljau, nearest first by the depth
// its net allows (src/ReferenceSearch.h). A box is dropped only when its control points' box
// provably excludes the ray or the distance range: so no root is missed, and the first box
// small enough to stop on is the nearest root, to within the tolerance (its certificate). Slow
// by design; use it in tests and as the comparison's reference. On a trimmed patch a root
// outside the region is passed over and the search goes on beyond it (the region test is
// core::TrimRegion, checked against analytic curves, and through this intersector against
// analytic trimmed surfaces).
#include "patchwork/core/Trim.h"

#include "patchwork/core/Camera.h"
#include "patchwork/core/Scene.h"


#include <optional>
#include <vector>

namespace render {

namespace reference {
struct Piece; // src/ReferenceSearch.h
}

struct ReferenceHit {
    // Distance along the ray of a point within tolerance() of the ray and of the nearest root
    // (along the ray that is tolerance() / |cos| at angle to the surface; a final Newton polish
    // removes most of it).
    double t;
    int patchIndex;     // -1 for plain meshes
    int meshIndex;      // -1 for patches
    double u, v;        // patch parameters at the hit (patches only)
    bool certain;       // false: the subdivision bound was reached before the tolerance
    glm::dvec3 normal{0.0}; // plain meshes: the triangle's unit normal
};

struct ReferenceStats {
    size_t boxes = 0; // boxes examined
    size_t rays = 0;
};

class ReferenceIntersector {
public:
    // `tolerance` in world units; 0: 1e-9 of the scene's size.
    explicit ReferenceIntersector(const core::Scene& scene, double tolerance = 0);
    ~ReferenceIntersector();
    ReferenceIntersector(ReferenceIntersector&&) noexcept;

    std::optional<ReferenceHit> nearest(const core::Ray& ray, double tMin, double tMax,
                                        ReferenceStats* stats = nullptr) const;
    double tolerance() const { return m_tolerance; }
    size_t pieceCount() const;

    struct Triangle {
        glm::dvec3 a, b, c;
        int mesh;
    };

private:
    std::vector<core::BSplineSurface> m_surfaces; // clamped patches, for the final polish
    std::vector<core::TrimRegion> m_regions;      // one per patch
    std::vector<double> m_trimTolerances;         // one per patch (TrimTolerance.h)
    bool nearTrim(int patch, double u, double v) const;
    std::vector<reference::Piece> m_pieces;
    std::vector<Triangle> m_triangles;
    core::Bounds m_triangleBounds;
    double m_tolerance;
    double m_magnitude = 0; // largest coordinate of the scene
};

} // namespace render
