#pragma once
// Patch -> plain indexed triangle mesh with exact normals from the partials.
#include "Evaluator.h"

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
