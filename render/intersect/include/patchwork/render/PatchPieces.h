#pragma once
// The direct method's procedural bounding boxes. A patch is cut into its Bezier pieces (one per
// knot span pair), and each is split into four by de Casteljau while it is not flat, up to a
// depth bound. Every piece keeps its own Bezier net: its box, convex hull and normal cone come
// from it (so they hold the piece for certain), and Newton evaluates it without a knot search.
// Below each box, quarters are made on first use only where a ray needs them, and kept.
#include "patchwork/render/RenderSettings.h"

#include "patchwork/core/BSplineSurface.h"
#include "patchwork/core/BezierPatch.h"
#include "patchwork/core/Bounds.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace render {

// Where a secondary ray leaves a patch: the hit it starts from and the side of the surface its
// origin was moved to (unit). The ray need not search that hit's piece when the piece's normal
// cone proves it cannot meet the piece again (PatchPiece::leavesForGood), nor any piece that
// lies below the plane it leaves across (PatchPiece::liesBelow).
struct SurfaceExit {
    int patchIndex = -1; // -1: not from a patch hit of the direct method
    int pieceIndex = -1;
    double u = 0, v = 0;
    glm::dvec3 side{0.0};
};

struct PieceQuarters;

class RefinementArena;

struct PatchPiece {
    double u0 = 0, u1 = 1, v0 = 0, v1 = 1;
    core::Bounds bounds;
    int depth = 0; // splits from the whole patch
    // Its Bezier net, owned by the PatchPieces (or the parent's quarters) that hold the piece;
    // points == nullptr: no net (a region spanning several knot spans).
    core::BezierNetView net;
    // The control points whose convex hull holds the piece (its net's, or the clamped
    // B-spline net's for a multi-span region).
    const glm::dvec3* hull = nullptr;
    int hullSize = 0;
    int refinementLevels = 0; // how many levels of quarters may still be made below
    RefinementArena* arena = nullptr; // where they are made: the patch's (null: none are)
    // Slabs holding the net: lo <= axis . P <= hi for every control point. slabs[0] is across
    // the piece (the normal cone's axis, or the corners' diagonals' normal; quarters keep
    // their box's): much thinner than the box for a flat piece. slabs[1] and slabs[2] lie
    // along it (the net's s direction, and the third axis; a zero axis when the net has no
    // s direction): the three make a box aligned with the piece, which a rotated piece fills
    // far better than its axis-aligned box.
    struct Slab {
        glm::dvec3 axis{0.0};
        double lo = 0, hi = 0;
    };
    Slab slabs[3];

    // A cone holding every normal the piece can have (from its tangent generators): a ray
    // whose direction d has |d . axis| > sine is nowhere tangent to the piece, so it meets
    // the piece at most once (the ray's projection of the piece is one to one). sine > 1: no
    // such cone (the piece folds too much to tell). Boxes have it from the build; quarters
    // work it out when a ray first asks (most are only ever culled).
    struct NormalCone {
        glm::dvec3 axis{0.0};
        double sine = 2.0;
    };
    NormalCone normalCone() const;
    void setNormalCone(const NormalCone& cone);
    // Tighter than the round cone: the extreme rays of the cone the piece's generator normals
    // span (every normal is a non-negative combination of them), or eight rays round it when
    // it has more. d is off every tangent plane when d . r has one strict sign for every ray
    // r. Made when a ray first finds the round cone too wide (count 0: no fan).
    struct NormalFan {
        static constexpr int kRays = 8;
        // The rays' coordinates, structure of arrays; slots past `count` repeat the last ray.
        double x[kRays]{}, y[kRays]{}, z[kRays]{};
        int count = 0;
        void add(const glm::dvec3& ray);
        // d . r has one strict sign for every ray r.
        bool keepsOff(const glm::dvec3& d) const;
        // d . r and side . r have one strict sign, the same, for every ray r.
        bool keepsOnOneSide(const glm::dvec3& d, const glm::dvec3& side) const;
    };
    // The piece's fan, made on first use by any thread and kept in its arena; null without a
    // net, an arena or a round cone.
    const NormalFan* normalFan() const;
    // The ray along d meets the piece at most once: the round cone or, where it is too wide,
    // the fan keeps d off every tangent plane (the ray's projection of the piece is one to one).
    bool singleRootFor(const glm::dvec3& d) const;
    // A ray from H + delta * side (delta > 0), H the piece's point at (u, v), in direction d
    // (both unit) meets the piece at no t > 0 when the normal cone keeps d and side on one
    // side of every tangent plane: any second point Q of the piece has Q - H in a plane whose
    // normal N lies in the cone, and N . (delta side + t d) = 0 gives t < 0. So a secondary
    // ray need not search the piece it leaves.
    bool leavesForGood(const glm::dvec3& d, const glm::dvec3& side, double u, double v) const;
    // The same conclusion for t > tMin where the cone cannot tell (a grazing ray), for a
    // piece of any patch: the piece lies below the plane through the ray's origin across
    // `side` by more than the ray rises above it by tMin. Bounded by the piece's net split at
    // `split` (local parameters); split at H, H is a corner of all four parts, so a piece
    // curving away from the ray passes at any grazing angle. False without a net or above
    // kMaxBelowOrder.
    static constexpr int kMaxBelowOrder = 8;
    bool liesBelow(const glm::dvec3& origin, const glm::dvec3& d, double tMin,
                   const glm::dvec3& side, double splitS, double splitT) const;
    bool hasNet() const { return net.points != nullptr; }
    // The four quarters (u fastest), made on first use by any thread and kept; null when
    // refinementLevels is 0, the piece has no net or no arena (it was not made by
    // subdividePatch), or kRefinementCacheBytes is spent.
    const PatchPiece* quarters() const;
    bool quartersMade() const { return m_quarters.load(std::memory_order_acquire) != nullptr; }

    PatchPiece() = default;
    PatchPiece(PatchPiece&& other) noexcept;
    PatchPiece& operator=(PatchPiece&&) = delete;
    PatchPiece(const PatchPiece&) = delete;
    ~PatchPiece();

private:
    mutable std::atomic<PieceQuarters*> m_quarters{nullptr};
    mutable std::atomic<int> m_coneState{0}; // 0: not worked out, 1: being stored, 2: stored
    mutable NormalCone m_cone;
    mutable std::atomic<const NormalFan*> m_fan{nullptr};
};

// One patch's boxes and the nets they point into.
struct PatchPieces {
    std::unique_ptr<RefinementArena> arena; // outlives the pieces whose quarters it holds
    std::vector<PatchPiece> pieces;
    std::vector<glm::dvec3> points; // all leaf nets, back to back
    std::vector<double> weights;    // the same layout; empty: polynomial
    // The pieces the boxes were split from (a Bezier span, its quarters, ...): their domains
    // and normal cones. ancestry[k] lists box k's, the span first (-1 past the last).
    struct Region {
        double u0, u1, v0, v1;
        PatchPiece::NormalCone cone;
    };
    static constexpr int kAncestry = 8;
    std::vector<Region> regions;
    std::vector<std::array<int32_t, kAncestry>> ancestry;
    size_t size() const { return pieces.size(); }
    // Whether a ray leaving box `from`'s surface at (u, v), as PatchPiece::leavesForGood says,
    // cannot meet box `to`: the two lie in one region (`from` itself, or the deepest piece
    // both were split from) that the ray cannot meet again.
    bool cannotMeet(int from, int to, const glm::dvec3& d, const glm::dvec3& side, double u,
                    double v) const;
    // Bytes held, quarters made so far included.
    size_t memoryBytes() const;
    PatchPieces();
    PatchPieces(PatchPieces&&) noexcept;
    PatchPieces& operator=(PatchPieces&&) noexcept;
    ~PatchPieces();
};

// Flat: the unit normals at both pairs of diagonally opposite corners have a dot product above
// the threshold.
bool isFlat(const core::BezierNetView& net, double threshold);

// The boxes (leaves of the flatness subdivision); settings.refinementLevels levels of quarters
// may be made below each.
PatchPieces subdividePatch(const core::BSplineSurface& surface,
                           const SubdivisionSettings& settings);

// The whole patch as one piece (its bounds and normal cone; its net when it is one Bezier
// patch), without refinement.
PatchPieces wholePatchPiece(const core::BSplineSurface& surface);

// Bytes of refinement made on first use and alive now, all scenes of the process.
size_t refinementCacheBytes();

// Quarters made so far below the boxes, all levels.
size_t refinementCount(const PatchPieces& pieces);

} // namespace render
