#pragma once
// Patches that meet along an edge (the same boundary control points and weights, in the same
// or the opposite order, over proportional knots) must be tessellated with the same points
// along it, or the mesh has T-junctions and cracks there. This finds such edges and merges the
// grids' parameter lines along them, so every shared edge gets the same vertices.
#include "patchwork/core/BSplineSurface.h"

#include <vector>

namespace core {

struct PatchGrid {
    const BSplineSurface* surface;
    std::vector<double> us, vs; // parameter lines, including the domain ends
};

struct SharedEdge {
    size_t a, b;       // grid indices
    int edgeA, edgeB;  // 0: u = u0, 1: u = u1, 2: v = v0, 3: v = v1
    bool reversed;     // b runs the other way along the edge
};

// Edges two different patches share; `tolerance` in world units for the control points.
std::vector<SharedEdge> findSharedEdges(const std::vector<PatchGrid>& grids, double tolerance);

// Adds to each grid the lines its partners have along every shared edge, until all agree.
void mergeSharedEdgeLines(std::vector<PatchGrid>& grids, const std::vector<SharedEdge>& edges);

} // namespace core
