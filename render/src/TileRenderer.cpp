#include "patchwork/render/TileRenderer.h"

#include "patchwork/render/Shading.h"

#include <QThread>

#include <algorithm>
#include <limits>

namespace render {

int effectiveThreads(int requested) {
    return requested > 0 ? requested : std::max(1, QThread::idealThreadCount());
}

namespace {

glm::dvec3 primarySample(const ShadingContext& ctx, const core::Ray& ray, RayStats& stats) {
    const double eps = rayEpsilon(ctx.scene);
    const std::optional<Hit> hit =
        ctx.scene.intersect(ray, eps, std::numeric_limits<double>::infinity(), stats);
    ++stats.primaryRays;
    stats.primaryHits += hit ? 1 : 0;
    return shade(ctx, ray, hit, stats);
}

} // namespace

bool renderTile(const RenderScene& scene, const RenderJob& job, const core::Lighting& lighting,
                const Tile& tile, const Pass& pass, Film& film, RayStats& stats,
                const std::atomic<bool>* cancel) {
    const ShadingContext ctx{scene, lighting, job.settings.maxReflectionDepth,
                             job.settings.shadows};
    const int W = job.width, H = job.height;
    const core::CameraRays cameraRays(job.camera, W, H);
    if (pass.blockSize > 1) { // coarse preview: one ray per block, filling the block
        const int b = pass.blockSize;
        for (int by = tile.y; by < tile.y + tile.height; by += b) {
            if (cancel && cancel->load(std::memory_order_relaxed))
                return false;
            for (int bx = tile.x; bx < tile.x + tile.width; bx += b) {
                const int bw = std::min(b, tile.x + tile.width - bx);
                const int bh = std::min(b, tile.y + tile.height - by);
                const core::Ray ray = cameraRays.ray(bx + 0.5 * bw, by + 0.5 * bh);
                const glm::vec3 c(primarySample(ctx, ray, stats));
                for (int y = by; y < by + bh; ++y)
                    for (int x = bx; x < bx + bw; ++x)
                        film.setPreview(x, y, c);
            }
        }
        return true;
    }
    const int n = job.settings.samplesPerPixel;
    const double eps = rayEpsilon(scene);
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    // Primary rays go in packets of 4 x 2 pixels (one sample each): coherent rays traverse
    // Embree together; each hit is then shaded on its own.
    constexpr int kBlockW = 4, kBlockH = 2;
    static_assert(kBlockW * kBlockH == RenderScene::kPacketSize);
    core::Ray rays[RenderScene::kPacketSize];
    std::optional<Hit> hits[RenderScene::kPacketSize];
    int xs[RenderScene::kPacketSize], ys[RenderScene::kPacketSize];
    for (int by = tile.y; by < tile.y + tile.height; by += kBlockH) {
        if (cancel && cancel->load(std::memory_order_relaxed))
            return false;
        for (int bx = tile.x; bx < tile.x + tile.width; bx += kBlockW)
            for (int s = pass.firstSample; s < pass.firstSample + pass.sampleCount; ++s) {
                int count = 0;
                for (int y = by; y < std::min(by + kBlockH, tile.y + tile.height); ++y)
                    for (int x = bx; x < std::min(bx + kBlockW, tile.x + tile.width); ++x) {
                        const glm::dvec2 p = samplePosition(x, y, s, n);
                        rays[count] = cameraRays.ray(x + p.x, y + p.y);
                        xs[count] = x;
                        ys[count] = y;
                        ++count;
                    }
                scene.intersectPacket(rays, count, eps, kInfinity, hits, stats);
                for (int k = 0; k < count; ++k) {
                    ++stats.primaryRays;
                    stats.primaryHits += hits[k] ? 1 : 0;
                    film.add(xs[k], ys[k], glm::vec3(shade(ctx, rays[k], hits[k], stats)));
                }
            }
    }
    return true;
}

} // namespace render
