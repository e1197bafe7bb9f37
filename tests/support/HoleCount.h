#pragma once
// Holes of the direct method: pixels whose centre ray truly meets a patch (confirmed by the
// independent ReferenceIntersector, which shares no code with the direct method's search) but
// that the scene under test misses. Candidates come from a fine tessellation, dilated by a pixel, so
// silhouettes are examined too.
#include "patchwork/render/RenderScene.h"

#include "patchwork/core/Camera.h"

namespace render {

struct HoleReport {
    size_t holes = 0;      // truly covered, missed by the scene under test
    size_t candidates = 0; // pixels examined exhaustively
    size_t covered = 0;    // pixels the scene under test covers
};

HoleReport countHoles(const RenderScene& scene, const core::Camera& camera, int width, int height);

// Shadow acne: pixels whose primary hit faces a light but whose shadow ray is blocked, on a
// scene where nothing can cast a shadow (a single convex surface).
size_t countShadowAcne(const RenderScene& scene, const core::Camera& camera, int width, int height);

} // namespace render
