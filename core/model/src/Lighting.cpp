#include "patchwork/core/Lighting.h"

#include <algorithm>
#include <cmath>

namespace core {

Lighting effectiveLighting(const core::Scene& scene, const core::Camera& camera) {
    Lighting l;
    l.lights = scene.lights;
    if (l.lights.empty())
        l.lights.push_back({camera.eye, glm::dvec3(1.0)});
    l.ambient = scene.ambient.value_or(kDefaultAmbient);
    l.background = kBackground;
    return l;
}

double linearToSrgb(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

} // namespace core
