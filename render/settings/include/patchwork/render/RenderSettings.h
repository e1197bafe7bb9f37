#pragma once
// What the user chooses for a render, and the one place every default lives: the CLI (its
// --help prints them), the render window, the viewport's overlays and the tests all read
// these structs and constants instead of typing numbers again.
#include "patchwork/core/Evaluator.h"
#include "patchwork/core/Scene.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace render {

enum class Method {
    Direct,      // Newton iteration on the exact surface, seeded from subdivided patch pieces
    Tessellated, // triangles from a uniform grid per knot span, exact vertex normals
    Reference,   // the independent subdivision intersector: slow, the truth for comparisons
};

std::string_view toString(Method method);
std::optional<Method> methodFromString(std::string_view text);

// Tolerances relative to the scene's size (its bounding-box diagonal), so a scene behaves the
// same in millimetres and in metres.
inline constexpr double kNewtonToleranceFraction = 1e-9; // |F| of a converged Newton root
inline constexpr double kRayEpsilonFraction = 1e-7;      // secondary rays' t minimum
inline constexpr double kSecondaryOffsetFraction = 1e-6; // secondary rays start this far out
inline constexpr double kOffsetUlps = 64; // ... plus this many ulps of the hit's magnitude

// The bounding-box diagonal of the scene's control nets and meshes (1 when empty, never 0).
double sceneSize(const core::Scene& scene);

struct SubdivisionSettings {
    double flatness = 0.8; // split while the corner normals' dot product is at or below this
    int maxDepth = 4;      // depth 1 is the first split into four
    // Below each box, quarters to this many more levels, tried only where Newton fails in the
    // box or meets the surface at a grazing angle (where the flatness test was not enough).
    int refinementLevels = 6; // made on first use, within kRefinementCacheBytes
    bool operator==(const SubdivisionSettings&) const = default;
};

struct GeometrySettings {
    Method method = Method::Direct;
    core::EvaluatorKind evaluator = core::EvaluatorKind::DeBoor;
    int tessellationLevel = 8; // steps per knot span, each direction
    SubdivisionSettings subdivision;
    double newtonTolerance = 0; // world units; 0: kNewtonToleranceFraction of the scene size
    bool operator==(const GeometrySettings&) const = default;
};

struct RenderSettings {
    GeometrySettings geometry;
    int samplesPerPixel = 1;
    int threads = 0; // 0: one per core
    int maxReflectionDepth = 4;
    bool shadows = true;
    uint32_t seed = 0; // the samples' jitter (spp > 1); 0: the default sequence
};

// Memory the direct method may spend, process-wide, on refinement made on first use (the
// quarters below its boxes). Past it, rays fall back on subdivision: as exact, slower. Under
// it, which quarters exist never depends on thread timing, so neither do images.
inline constexpr size_t kRefinementCacheBytes = size_t(256) << 20;

// Image size when nothing else decides it (the CLI without --size).
inline constexpr int kDefaultWidth = 800;
inline constexpr int kDefaultHeight = 600;

// Ranges the front ends accept.
inline constexpr int kMaxImageSide = 16384;
inline constexpr int kMaxSamplesPerPixel = 4096;
inline constexpr int kMaxThreads = 256;
inline constexpr int kMaxTessellationLevel = 256;
inline constexpr int kMaxSubdivisionDepth = 12;

} // namespace render
