#include "patchwork/render/Shading.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace render {

glm::dvec3 secondaryOrigin(const RenderScene& scene, const Hit& hit,
                           const glm::dvec3& facingGeometricNormal) {
    // Relative to the scene, plus what double can resolve at the hit's distance from the
    // origin (far from the origin the scene-relative offset alone drowns in rounding).
    const glm::dvec3 a = glm::abs(hit.position);
    const double magnitude = std::max({a.x, a.y, a.z});
    const double offset = kSecondaryOffsetFraction * scene.sceneSize() +
                          kOffsetUlps * std::numeric_limits<double>::epsilon() * magnitude;
    return hit.position + facingGeometricNormal * offset;
}

double rayEpsilon(const RenderScene& scene) {
    return kRayEpsilonFraction * scene.sceneSize();
}

glm::dvec3 radiance(const ShadingContext& c, const core::Ray& ray, RayStats& stats, int depth) {
    const double eps = rayEpsilon(c.scene);
    return shade(c, ray,
                 c.scene.intersect(ray, eps, std::numeric_limits<double>::infinity(), stats), stats,
                 depth);
}

namespace {

// Both normals turned towards the viewer (two-sided surfaces).
struct Facing {
    glm::dvec3 n, ng;
};
Facing facing(const core::Ray& ray, const Hit& hit) {
    const glm::dvec3 toEye = -ray.direction;
    return {glm::dot(hit.normal, toEye) < 0 ? -hit.normal : hit.normal,
            glm::dot(hit.geometricNormal, toEye) < 0 ? -hit.geometricNormal : hit.geometricNormal};
}

} // namespace

LightSample lightSample(const ShadingContext& c, const core::Ray& ray, const Hit& hit,
                        const core::PointLight& light) {
    LightSample sample;
    const Facing f = facing(ray, hit);
    glm::dvec3 toLight = light.position - hit.position;
    const double distance = glm::length(toLight);
    if (distance <= 0)
        return sample;
    toLight /= distance;
    const double lambert = glm::dot(f.n, toLight);
    if (lambert <= 0 || glm::dot(f.ng, toLight) <= 0)
        return sample;
    const double eps = rayEpsilon(c.scene);
    sample.lit = true;
    sample.toLight = toLight;
    sample.lambert = lambert;
    sample.shadowRay = {secondaryOrigin(c.scene, hit, f.ng), toLight};
    sample.tMin = eps;
    sample.tMax = distance - eps;
    sample.exit = {hit.patchIndex, hit.pieceIndex, hit.u, hit.v, f.ng};
    return sample;
}

glm::dvec3 shade(const ShadingContext& c, const core::Ray& ray, const std::optional<Hit>& found,
                 RayStats& stats, int depth, const uint8_t* lightVisible) {
    if (!found)
        return c.lighting.background;
    const Hit& hit = *found;
    const core::Material& m = *hit.material;
    const glm::dvec3 toEye = -ray.direction;
    const Facing f = facing(ray, hit);
    const glm::dvec3 n = f.n;
    const glm::dvec3 origin = secondaryOrigin(c.scene, hit, f.ng);

    glm::dvec3 colour = c.lighting.ambient * m.diffuse;
    for (size_t i = 0; i < c.lighting.lights.size(); ++i) {
        const core::PointLight& light = c.lighting.lights[i];
        const LightSample sample = lightSample(c, ray, hit, light);
        if (!sample.lit)
            continue;
        if (c.shadows && (lightVisible ? !lightVisible[i]
                                       : c.scene.occluded(sample.shadowRay, sample.tMin,
                                                          sample.tMax, stats, &sample.exit)))
            continue;
        const glm::dvec3 halfway = glm::normalize(sample.toLight + toEye);
        const double specular = std::pow(std::max(0.0, glm::dot(n, halfway)), m.phongExponent);
        colour += light.color * (m.diffuse * sample.lambert + m.specular * specular);
    }
    if (m.reflectance > 0 && depth < c.maxReflectionDepth) {
        const glm::dvec3 reflected =
            glm::normalize(ray.direction - 2 * glm::dot(ray.direction, n) * n);
        const glm::dvec3 mirrored = radiance(c, {origin, reflected}, stats, depth + 1);
        colour = (1 - m.reflectance) * colour + m.reflectance * mirrored;
    }
    return colour;
}

} // namespace render
