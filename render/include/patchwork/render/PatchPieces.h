#pragma once
// The direct method's procedural bounding boxes: each patch's domain split into four, and again
// while a region is not flat, up to a depth bound. Each box comes from the control net of its
// sub-rectangle (convex hull property), so it contains its piece of surface for certain.
#include "patchwork/render/RenderSettings.h"

#include "patchwork/core/BSplineSurface.h"
#include "patchwork/core/Bounds.h"

#include <vector>

namespace render {

struct PatchPiece {
    double u0 = 0, u1 = 1, v0 = 0, v1 = 1;
    core::Bounds bounds;
    int depth = 0;                    // 1 = first split
    std::vector<glm::dvec3> hull;     // the piece's control points: their convex hull holds it
    std::vector<PatchPiece> children; // its four quarters (refinement), or none
    // A cone holding every normal the piece can have (from its tangent generators): a ray
    // whose direction d has |d . axis| > sine is nowhere tangent to the piece, so it meets
    // the piece at most once (the ray's projection of the piece is one to one). sine > 1: no
    // such cone (the piece folds too much to tell).
    glm::dvec3 normalAxis{0.0};
    double normalSine = 2.0;
    // When the piece lies in one knot span its net is a Bezier net: its degrees and (rational
    // nets) weights, so the subdivision fallback can use it without extracting it again.
    int bezierDegree[2] = {0, 0}; // 0: the net spans several knot spans
    std::vector<double> weights;  // empty: polynomial
    bool singleRootFor(const glm::dvec3& d) const;
};

// Flat: the unit normals at both pairs of diagonally opposite corners have a dot product above
// the threshold.
bool isFlat(const core::BSplineSurface& surface, core::EvaluatorKind evaluator, double u0,
            double u1, double v0, double v1, double threshold);

// The boxes (leaves of the flatness subdivision), each with settings.refinementLevels levels
// of quarters below it.
std::vector<PatchPiece> subdividePatch(const core::BSplineSurface& surface,
                                       core::EvaluatorKind evaluator,
                                       const SubdivisionSettings& settings);

// The whole patch as one piece (its net, bounds and normal cone), without refinement.
PatchPiece wholePatchPiece(const core::BSplineSurface& surface);

// Pieces below the boxes, all levels.
size_t refinementCount(const std::vector<PatchPiece>& pieces);

} // namespace render
