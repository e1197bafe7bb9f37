#pragma once
// Patch -> plain indexed triangle mesh with exact normals from the partials.
#include "patchwork/core/Evaluator.h"

#include <glm/vec2.hpp>

#include <cstdint>
#include <vector>

namespace core {

struct TriangleMesh {
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec3> normals; // unit, from Su x Sv (with the degenerate fallback)
    std::vector<glm::dvec2> uvs;
    std::vector<uint32_t> indices; // three per triangle
    size_t triangleCount() const { return indices.size() / 3; }
};

// Parameter values: every non-empty knot span of the domain split into `steps` equal parts.
std::vector<double> uniformParameters(const BSplineSurface& surface, ParamDir dir, int steps);

// A grid of (u, v) samples with `stepsPerSpan` steps in every knot span, two triangles a cell.
TriangleMesh tessellateUniform(const BSplineSurface& surface, int stepsPerSpan,
                               EvaluatorKind evaluator = EvaluatorKind::DeBoor);

} // namespace core

namespace core {

// Largest distance between the surface and the mesh, measured at `samplesPerCell`^2 parameter
// points inside every grid cell (each compared with the point of its triangle at the same
// parameters: an upper bound of the distance to the mesh at that surface point).
double measuredDeviation(const BSplineSurface& surface, const std::vector<double>& us,
                         const std::vector<double>& vs, int samplesPerCell = 4,
                         EvaluatorKind evaluator = EvaluatorKind::DeBoor);

// A proven upper bound on how far a grid cell's surface lies from the cell's two triangles
// (at the same parameters), from the cell's Bezier net: its points' distance from the
// bilinear patch of its corners, the reparametrisation of a rational net, and a quarter of
// the twist. The cell must lie inside one knot span.
struct CellBound {
    double total = 0;
    double bendU = 0, bendV = 0; // largest second differences of the net along u and v
    double twist = 0;
};
CellBound cellDeviationBound(const BSplineSurface& surface, double u0, double u1, double v0,
                             double v1);
// The largest cell bound of a grid whose lines include every knot.
double deviationBound(const BSplineSurface& surface, const std::vector<double>& us,
                      const std::vector<double>& vs);

struct AdaptiveResult {
    TriangleMesh mesh;
    std::vector<double> us, vs; // the grid's parameter lines
    double deviation;           // a proven upper bound (deviationBound of the grid)
    bool converged;             // deviation <= tolerance within the refinement bound
};

// Refines a tensor grid (starting at every knot span) until every cell's proven bound is
// within `tolerance` (world units). The grid stays a full tensor grid, so the mesh has
// no cracks and no T-junctions inside the patch. Refinement stops after `maxLines` parameter
// lines per direction.
AdaptiveResult tessellateAdaptive(const BSplineSurface& surface, double tolerance,
                                  EvaluatorKind evaluator = EvaluatorKind::DeBoor,
                                  int maxLines = 2049);

// The mesh of a given parameter grid.
TriangleMesh tessellateGrid(const BSplineSurface& surface, const std::vector<double>& us,
                            const std::vector<double>& vs,
                            EvaluatorKind evaluator = EvaluatorKind::DeBoor);

} // namespace core
