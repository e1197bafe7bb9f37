#include "ReferenceAudit.h"

#include "patchwork/core/Evaluator.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace test_support {

namespace {

// One ray's verdict: where the scene under test and the reference disagree.
void classify(PixelAudit& audit, const core::Ray& ray,
              const std::optional<render::ReferenceHit>& truth,
              const std::optional<render::Hit>& found, double depthTolerance) {
    ++audit.pixels;
    audit.hits += truth.has_value();
    if (truth && !found) {
        ++audit.misses;
    } else if (!truth && found) {
        ++audit.extras;
    } else if (truth && found && std::abs(found->t - truth->t) > depthTolerance) {
        ++audit.wrongDepth;
        if (std::getenv("PATCHWORK_AUDIT_VERBOSE"))
            std::fprintf(stderr,
                         "ray (%.9g %.9g %.9g) -> (%.9g %.9g %.9g): t %.9g (patch %d, u %.6g "
                         "v %.6g), reference %.9g (patch %d, u %.6g v %.6g%s)\n",
                         ray.origin.x, ray.origin.y, ray.origin.z, ray.direction.x,
                         ray.direction.y, ray.direction.z, found->t, found->patchIndex, found->u,
                         found->v, truth->t, truth->patchIndex, truth->u, truth->v,
                         truth->certain ? "" : ", uncertain");
    }
}

} // namespace

PixelAudit auditAgainstReference(const render::RenderScene& scene,
                                 const render::ReferenceIntersector& reference,
                                 const core::Camera& camera, int width, int height,
                                 double depthTolerance) {
    if (depthTolerance <= 0)
        depthTolerance = 1e-6 * scene.sceneSize();
    PixelAudit audit;
    render::RayStats stats;
    const double inf = std::numeric_limits<double>::infinity();
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const core::Ray ray = camera.ray(x + 0.5, y + 0.5, width, height);
            const auto truth = reference.nearest(ray, 0, inf);
            const auto found = scene.intersect(ray, 0, inf, stats);
            classify(audit, ray, truth, found, depthTolerance);
        }
    return audit;
}

PixelAudit auditReflections(const render::RenderScene& scene,
                            const render::ReferenceIntersector& reference,
                            const core::Camera& camera, int width, int height,
                            double depthTolerance) {
    if (depthTolerance <= 0)
        depthTolerance = 1e-6 * scene.sceneSize();
    const double offset = render::kSecondaryOffsetFraction * scene.sceneSize();
    PixelAudit audit;
    render::RayStats stats;
    const double inf = std::numeric_limits<double>::infinity();
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const core::Ray primary = camera.ray(x + 0.5, y + 0.5, width, height);
            const auto first = reference.nearest(primary, 0, inf);
            if (!first || first->patchIndex < 0)
                continue;
            const core::BSplineSurface& s = scene.scene().patches[first->patchIndex].surface;
            const core::SurfacePoint p = core::evaluateDeBoor(s, first->u, first->v);
            glm::dvec3 n = core::unitNormal(core::EvaluatorKind::DeBoor, s, first->u, first->v, p);
            if (glm::dot(n, primary.direction) > 0)
                n = -n;
            const glm::dvec3 d =
                glm::normalize(primary.direction - 2 * glm::dot(primary.direction, n) * n);
            const core::Ray ray{p.position + offset * n, d};
            const auto truth = reference.nearest(ray, offset, inf);
            const auto found = scene.intersect(ray, offset, inf, stats);
            classify(audit, ray, truth, found, depthTolerance);
        }
    return audit;
}

} // namespace test_support
