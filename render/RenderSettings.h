#pragma once
// What the user chooses for a render; plain data shared by the CLI, the GUI and the tests.
#include "core/Evaluator.h"

#include <optional>
#include <string_view>

namespace render {

enum class Method {
    Direct,      // Newton iteration on the exact surface, seeded from subdivided patch pieces
    Tessellated, // triangles from a uniform grid per knot span, exact vertex normals
};

std::string_view toString(Method method);
std::optional<Method> methodFromString(std::string_view text);

struct SubdivisionSettings {
    double flatness = 0.8; // split while the corner normals' dot product is at or below this
    int maxDepth = 4;      // depth 1 is the first split into four
    // Below each box, quarters to this many more levels, tried only where Newton fails in the
    // box or meets the surface at a grazing angle (where the flatness test was not enough).
    int refinementLevels = 3;
    bool operator==(const SubdivisionSettings&) const = default;
};

struct GeometrySettings {
    Method method = Method::Direct;
    core::EvaluatorKind evaluator = core::EvaluatorKind::DeBoor;
    int tessellationLevel = 8; // steps per knot span, each direction
    SubdivisionSettings subdivision;
    double newtonTolerance = 0; // world units; 0: 1e-9 of the scene's diagonal
    bool operator==(const GeometrySettings&) const = default;
};

struct RenderSettings {
    GeometrySettings geometry;
    int samplesPerPixel = 1;
    int threads = 0; // 0: one per core
    int maxReflectionDepth = 4;
    bool shadows = true;
};

} // namespace render
