#pragma once
// A whole render on a thread pool, waiting for it: for the command line, tests and benchmarks.
#include "patchwork/render/TileRenderer.h"

#include <functional>

namespace render {

struct RenderResult {
    Film film;
    RenderStats stats;
};

// `progress` (may be empty) is called from the calling thread with the fraction done.
RenderResult renderBlocking(const RenderScene& scene, const RenderJob& job,
                            const std::function<void(double)>& progress = {});
// The same, stopping when `cancel` is set: then Error::cancelled(), never a partial film.
core::Result<RenderResult> renderBlocking(const RenderScene& scene, const RenderJob& job,
                                          const std::function<void(double)>& progress,
                                          const std::atomic<bool>& cancel);

} // namespace render
