#include "HoleCount.h"

#include "patchwork/core/Lighting.h"
#include "patchwork/render/ReferenceIntersector.h"
#include "patchwork/render/Shading.h"

#include <glm/geometric.hpp>

#include <limits>

namespace render {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

} // namespace

HoleReport countHoles(const RenderScene& scene, const core::Camera& camera, int width, int height) {
    HoleReport report;
    GeometrySettings fine;
    fine.method = Method::Tessellated;
    fine.tessellationLevel = 64;
    const RenderScene reference(std::shared_ptr<const core::Scene>(&scene.scene(), [](auto*) {}),
                                fine);
    std::vector<uint8_t> near(size_t(width) * height, 0);
    RayStats stats;
    std::vector<uint8_t> covered(size_t(width) * height, 0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const core::Ray ray = camera.ray(x + 0.5, y + 0.5, width, height);
            covered[size_t(y) * width + x] = scene.intersect(ray, 0, kInfinity, stats).has_value();
            if (reference.intersect(ray, 0, kInfinity, stats))
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int nx = x + dx, ny = y + dy;
                        if (nx >= 0 && ny >= 0 && nx < width && ny < height)
                            near[size_t(ny) * width + nx] = 1;
                    }
        }
    // The truth: the independent reference intersector (it shares no code with the direct
    // method's search), a hit only where its subdivision reached the tolerance.
    const ReferenceIntersector truth(scene.scene());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const size_t i = size_t(y) * width + x;
            report.covered += covered[i];
            if (covered[i] || !near[i])
                continue;
            ++report.candidates;
            const core::Ray ray = camera.ray(x + 0.5, y + 0.5, width, height);
            if (const auto hit = truth.nearest(ray, 0, kInfinity); hit && hit->certain)
                ++report.holes;
        }
    return report;
}

size_t countShadowAcne(const RenderScene& scene, const core::Camera& camera, int width,
                       int height) {
    const core::Lighting lighting = core::effectiveLighting(scene.scene(), camera);
    size_t acne = 0;
    RayStats stats;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const core::Ray ray = camera.ray(x + 0.5, y + 0.5, width, height);
            const auto hit = scene.intersect(ray, 0, kInfinity, stats);
            if (!hit)
                continue;
            const glm::dvec3 n =
                glm::dot(hit->normal, ray.direction) < 0 ? hit->normal : -hit->normal;
            const glm::dvec3 ng = glm::dot(hit->geometricNormal, ray.direction) < 0
                                      ? hit->geometricNormal
                                      : -hit->geometricNormal;
            for (const auto& light : lighting.lights) {
                glm::dvec3 l = light.position - hit->position;
                const double d = glm::length(l);
                l /= d;
                if (glm::dot(n, l) < 0.02 || glm::dot(ng, l) < 0.02)
                    continue; // (nearly) facing away: dark anyway, not acne
                // The same shadow ray the shader casts.
                const glm::dvec3 origin = secondaryOrigin(scene, *hit, ng);
                const double eps = rayEpsilon(scene);
                if (scene.occluded({origin, l}, eps, d - eps, stats)) {
                    ++acne;
                    break;
                }
            }
        }
    return acne;
}

} // namespace render
