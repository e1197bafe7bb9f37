#pragma once
// What the tessellation's sources share and nobody else needs.
#include "patchwork/core/BSplineSurface.h"
#include "patchwork/core/Evaluator.h"

#include <glm/vec2.hpp>

#include <cstdint>
#include <vector>

namespace tessellation {

// The diagonal of the control net's bounding box.
double patchSize(const core::BSplineSurface& surface);

// The part of the plane an odd number of the closed polylines `loops` enclose, triangulated
// with `points` inside it as further vertices: a constrained Delaunay triangulation (CGAL),
// its faces told inside from outside by how many constraints a walk from infinity crosses.
// Loops may touch and cross each other (crossings become vertices). Triangles are
// counter-clockwise.
struct PlaneTriangulation {
    std::vector<glm::dvec2> vertices;
    std::vector<uint32_t> indices;
};
PlaneTriangulation triangulateRegion(const std::vector<glm::dvec2>& points,
                                     const std::vector<std::vector<glm::dvec2>>& loops);

// The triangles of a trimmed tessellation that stray from the surface by more than `tolerance`,
// measured inside each (`at`: the surface at the vertices): for each, the sample point
// that strays most, where a vertex added brings the triangles to the surface. Triangles of
// three corners of one cell of the grid `us` x `vs` are the grid's own and skipped.
struct Straying {
    std::vector<glm::dvec2> points;
    double deviation = 0; // the largest measured, skipped triangles aside
};
Straying strayingPoints(const core::BSplineSurface& surface, const PlaneTriangulation& plane,
                        const std::vector<core::SurfacePoint>& at, const std::vector<double>& us,
                        const std::vector<double>& vs, double tolerance, core::EvaluatorKind evaluator);

} // namespace tessellation
