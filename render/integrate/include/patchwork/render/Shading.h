#pragma once
// Blinn-Phong with hard shadows and mirror reflection: one code path for both methods, so any
// difference between them comes from geometry.
#include "patchwork/core/Lighting.h"
#include "patchwork/render/RenderScene.h"

namespace render {

struct ShadingContext {
    const RenderScene& scene;
    const core::Lighting& lighting;
    int maxReflectionDepth;
    bool shadows;
};

// Secondary rays start a little off the surface on the side they leave from (against
// self-intersection: shadow acne), and ignore hits closer than rayEpsilon.
glm::dvec3 secondaryOrigin(const RenderScene& scene, const Hit& hit,
                           const glm::dvec3& facingGeometricNormal);
double rayEpsilon(const RenderScene& scene);

// Linear RGB seen along the ray, tracing it first.
glm::dvec3 radiance(const ShadingContext& context, const core::Ray& ray, RayStats& stats,
                    int depth = 0);

// What a light contributes at a hit seen along a ray, before shadows: `lit` is false when the
// light is behind the surface; otherwise `shadowRay` over (tMin, tMax) decides.
struct LightSample {
    bool lit = false;
    glm::dvec3 toLight{0.0};
    double lambert = 0;
    core::Ray shadowRay;
    double tMin = 0, tMax = 0;
    SurfaceExit exit; // where the shadow ray leaves the surface
};
LightSample lightSample(const ShadingContext& context, const core::Ray& ray, const Hit& hit,
                        const core::PointLight& light);

// Linear RGB for a ray whose nearest hit (or miss) is already known. `lightVisible` (one entry
// per light, 1: not in shadow) gives the shadow rays' answers when the caller traced them
// already (in packets); otherwise they are traced here.
glm::dvec3 shade(const ShadingContext& context, const core::Ray& ray, const std::optional<Hit>& hit,
                 RayStats& stats, int depth = 0, const uint8_t* lightVisible = nullptr);

} // namespace render
