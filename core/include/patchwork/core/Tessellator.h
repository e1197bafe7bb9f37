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

struct AdaptiveResult {
    TriangleMesh mesh;
    std::vector<double> us, vs; // the grid's parameter lines
    double deviation;           // measured, with measuredDeviation's default sampling
    bool converged;             // deviation <= tolerance within the refinement bound
};

// Refines a tensor grid (starting at every knot span) until every cell lies within
// `tolerance` (world units) of the surface. The grid stays a full tensor grid, so the mesh has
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
