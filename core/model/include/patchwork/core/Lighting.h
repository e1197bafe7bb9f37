#pragma once
// The lights, ambient and background both the viewport and the ray tracer use, so that they
// show the same picture.
#include "patchwork/core/Scene.h"

#include <vector>

namespace core {

struct Lighting {
    std::vector<core::PointLight> lights;
    glm::dvec3 ambient;
    glm::dvec3 background; // linear RGB of rays that hit nothing
};

inline constexpr glm::dvec3 kDefaultAmbient{0.1, 0.1, 0.1};
inline constexpr glm::dvec3 kBackground{0.05, 0.055, 0.065};

// The scene's lights, or one white headlight at the eye when it has none.
Lighting effectiveLighting(const core::Scene& scene, const core::Camera& camera);

// Linear to display (sRGB transfer curve), clamped to 0..1.
double linearToSrgb(double linear);

} // namespace core
