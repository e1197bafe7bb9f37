#pragma once
// Tessellated meshes for other tools, written through OpenMesh: OBJ (normals, texture
// coordinates), binary PLY, binary STL, OFF.
#include "patchwork/core/Evaluator.h"
#include "patchwork/core/Scene.h"

#include <string>
#include <vector>

namespace io {

struct ExportOptions {
    double tolerance = 0;     // > 0: adaptive to this chordal tolerance (world units)
    int level = 8;            // otherwise: uniform, steps per knot span
    std::vector<int> patches; // indices of T blocks; empty: every patch and every plain mesh
    bool normals = true;
    bool textureCoordinates = true; // (u, v) of each vertex (formats that carry them)
    core::EvaluatorKind evaluator = core::EvaluatorKind::DeBoor;
};

struct ExportReport {
    size_t vertices = 0;
    size_t triangles = 0;
    double maxDeviation = 0; // the grids' proven bound on the distance between surfaces and
                             // mesh, and what trimmed faces' edges and triangles measured
};

// Writes the mesh; the format follows the extension. The file appears whole or not at all;
// failures throw core::Error.
ExportReport exportMesh(const core::Scene& scene, const ExportOptions& options,
                        const std::string& path);

} // namespace io
