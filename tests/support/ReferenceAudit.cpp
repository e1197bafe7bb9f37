#include "ReferenceAudit.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace test_support {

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
            ++audit.pixels;
            audit.hits += truth.has_value();
            if (truth && !found)
                ++audit.misses;
            else if (!truth && found)
                ++audit.extras;
            else if (truth && found && std::abs(found->t - truth->t) > depthTolerance) {
                ++audit.wrongDepth;
                if (std::getenv("PATCHWORK_AUDIT_VERBOSE"))
                    std::fprintf(stderr, "pixel %d %d: t %.9g (patch %d, u %.6g v %.6g), reference %.9g "
                                 "(patch %d, u %.6g v %.6g%s)\n", x, y, found->t, found->patchIndex,
                                 found->u, found->v, truth->t, truth->patchIndex, truth->u, truth->v,
                                 truth->certain ? "" : ", uncertain");
            }
        }
    return audit;
}

} // namespace test_support
