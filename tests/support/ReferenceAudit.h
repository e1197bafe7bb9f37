#pragma once
// Every pixel's nearest hit of a scene under test against the reference intersector: misses
// (the reference hits, the scene does not), extras (the other way round) and wrong depths
// (both hit, t differs by more than a tolerance): a pixel showing a farther surface counts.
#include "patchwork/render/ReferenceIntersector.h"
#include "patchwork/render/RenderScene.h"

namespace test_support {

struct PixelAudit {
    size_t pixels = 0;
    size_t hits = 0;       // the reference hits
    size_t misses = 0;     // the reference hits, the scene under test does not
    size_t extras = 0;     // the scene under test hits, the reference does not
    size_t wrongDepth = 0; // both hit, |t - t_reference| > depth tolerance
    size_t wrong() const { return misses + extras + wrongDepth; }
};

// `depthTolerance` 0: 1e-6 of the scene size.
PixelAudit auditAgainstReference(const render::RenderScene& scene,
                                 const render::ReferenceIntersector& reference,
                                 const core::Camera& camera, int width, int height,
                                 double depthTolerance = 0);

// The same for mirror rays: from each pixel's reference hit (a little off the surface),
// reflected about the exact normal, traced by both.
PixelAudit auditReflections(const render::RenderScene& scene,
                            const render::ReferenceIntersector& reference,
                            const core::Camera& camera, int width, int height,
                            double depthTolerance = 0);

} // namespace test_support
