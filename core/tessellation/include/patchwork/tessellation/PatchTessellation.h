#pragma once
// A patch as triangles, trimmed where it has trim loops: the one tessellation the viewport, the
// tessellated method and mesh export share.
#include "patchwork/core/Scene.h"
#include "patchwork/core/Tessellator.h"

#include <glm/vec2.hpp>

#include <vector>

namespace tessellation {

// The trim loops as closed polylines in (u, v) (the first point not repeated at the end). Each
// edge, mapped onto the surface, stays within `tolerance` (world units) of the surface along the
// curve, measured at its quarter points, and spans at most `cellFraction` of the grid cell it
// crosses, so the boundary is never coarser than the grid beside it.
struct SampledLoops {
    std::vector<std::vector<glm::dvec2>> loops;
    double deviation = 0; // the largest measured distance of the curve's surface points from
                          // the edges that stand for them
};
SampledLoops sampleTrimLoops(const core::BSplineSurface& surface,
                             const std::vector<core::TrimLoop>& loops, const std::vector<double>& us,
                             const std::vector<double>& vs, double tolerance, double cellFraction,
                             core::EvaluatorKind evaluator = core::EvaluatorKind::DeBoor);

// Whether triangles the triangulation makes are refined until they lie within the tolerance
// (what every display, render and export wants), or left as they are (an integration of the
// exact surface over the (u, v) triangles, where only the region matters).
enum class Refinement { ToTolerance, None };

struct TrimmedTessellation {
    core::TriangleMesh mesh;
    double boundaryDeviation = 0; // SampledLoops::deviation
    double interiorDeviation = 0; // the largest measured inside triangles that are not grid
                                  // cells' own (within the tolerance unless refining gave up or
                                  // the tolerance is finer than the grid's bound; 0 unmeasured)
};

// The region of the patch inside its trim loops (docs/s3d.md, "Trim loops") over the grid `us` x
// `vs` (lines through every knot): the grid points inside the region, the sampled loops as
// constraints of a constrained Delaunay triangulation, the triangles inside kept (even-odd over
// the loops, as the region rule says), the surface evaluated at every vertex. Triangles wind as
// the untrimmed grid's do (counter-clockwise in (u, v)). Triangles that are not a grid cell's
// own are measured against the surface inside and refined until they lie within `tolerance`
// (when the grid's own bound is within it: an adaptive grid's, or the default below).
// `tolerance` <= 0: the grid's own proven deviation bound, at least 1e-4 of the patch's size.
TrimmedTessellation tessellateTrimmed(const core::BSplineSurface& surface,
                                      const std::vector<core::TrimLoop>& loops,
                                      const std::vector<double>& us, const std::vector<double>& vs,
                                      double tolerance,
                                      core::EvaluatorKind evaluator = core::EvaluatorKind::DeBoor,
                                      Refinement refinement = Refinement::ToTolerance);

// `stepsPerSpan` steps in every knot span; trimmed when the patch has loops.
core::TriangleMesh tessellatePatch(const core::PatchObject& patch, int stepsPerSpan,
                                   core::EvaluatorKind evaluator = core::EvaluatorKind::DeBoor);

// A grid's mesh, trimmed when `loops` is not empty (the mesh export's path: its grids are
// refined adaptively and merged along shared edges first).
core::TriangleMesh tessellateGridTrimmed(const core::BSplineSurface& surface,
                                         const std::vector<core::TrimLoop>& loops,
                                         const std::vector<double>& us,
                                         const std::vector<double>& vs, double tolerance,
                                         core::EvaluatorKind evaluator = core::EvaluatorKind::DeBoor,
                                         Refinement refinement = Refinement::ToTolerance);

} // namespace tessellation
