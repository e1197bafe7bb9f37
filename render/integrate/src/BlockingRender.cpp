#include "patchwork/render/BlockingRender.h"

#include <QThreadPool>

#include <chrono>
#include <mutex>

namespace render {

namespace {

RenderResult render(const RenderScene& scene, const RenderJob& job,
                    const std::function<void(double)>& progress, const std::atomic<bool>* cancel,
                    bool& cancelled) {
    RenderResult result;
    const PixelWindow window = job.window();
    result.film = Film(window.width, window.height, window.x, window.y);
    result.stats.buildSeconds = scene.buildSeconds();
    result.stats.boxes = scene.boxCount();
    result.stats.triangles = scene.triangleCount();
    const core::Lighting lighting = core::effectiveLighting(scene.scene(), job.camera);
    const int threads = effectiveThreads(job.settings.threads);
    const std::vector<Tile> tiles =
        makeTiles(Tile{window.x, window.y, window.width, window.height}, threads);
    const std::vector<Pass> passes = makePasses(job.settings.samplesPerPixel, false);

    QThreadPool pool;
    pool.setMaxThreadCount(threads);
    std::mutex mutex;
    std::atomic<bool> interrupted{false};
    const auto start = std::chrono::steady_clock::now();
    size_t done = 0;
    const size_t total = tiles.size() * passes.size();
    for (const Pass& pass : passes) {
        for (const Tile& tile : tiles)
            pool.start([&, tile, pass] {
                RayStats local;
                const bool complete =
                    renderTile(scene, job, lighting, tile, pass, result.film, local, cancel);
                std::lock_guard lock(mutex);
                result.stats.rays += local;
                if (!complete)
                    interrupted = true;
                ++done;
            });
        // Progress from this thread while the pool works.
        while (!pool.waitForDone(100))
            if (progress) {
                std::lock_guard lock(mutex);
                progress(double(done) / total);
            }
        if (interrupted)
            break;
    }
    result.stats.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (progress && !interrupted)
        progress(1.0);
    cancelled = interrupted;
    return result;
}

} // namespace

RenderResult renderBlocking(const RenderScene& scene, const RenderJob& job,
                            const std::function<void(double)>& progress) {
    bool interrupted = false;
    return render(scene, job, progress, nullptr, interrupted);
}

core::Result<RenderResult> renderBlocking(const RenderScene& scene, const RenderJob& job,
                                          const std::function<void(double)>& progress,
                                          const std::atomic<bool>& cancel) {
    bool interrupted = false;
    RenderResult result = render(scene, job, progress, &cancel, interrupted);
    if (interrupted)
        return core::Error::cancelled();
    return result;
}

} // namespace render
