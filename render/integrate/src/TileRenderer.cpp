#include "patchwork/render/TileRenderer.h"

#include "patchwork/render/Shading.h"

#include <QThread>

#include <algorithm>
#include <vector>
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

// The shadow rays of a packet's hits, one packet per light: visible[k * lights + i] is 1 when
// light i reaches hit k (or shadows are off, or the light is behind the surface: then shade()
// does not read it).
void traceShadowPackets(const ShadingContext& ctx, const core::Ray* rays,
                        const std::optional<Hit>* hits, int count, std::vector<uint8_t>& visible,
                        RayStats& stats) {
    const size_t lights = ctx.lighting.lights.size();
    std::fill(visible.begin(), visible.end(), uint8_t(1));
    if (!ctx.shadows)
        return;
    for (size_t i = 0; i < lights; ++i) {
        core::Ray shadow[RenderScene::kPacketSize];
        double tMin[RenderScene::kPacketSize], tMax[RenderScene::kPacketSize];
        SurfaceExit exits[RenderScene::kPacketSize];
        int lane[RenderScene::kPacketSize];
        int n = 0;
        for (int k = 0; k < count; ++k) {
            if (!hits[k])
                continue;
            const LightSample sample = lightSample(ctx, rays[k], *hits[k], ctx.lighting.lights[i]);
            if (!sample.lit)
                continue;
            shadow[n] = sample.shadowRay;
            tMin[n] = sample.tMin;
            tMax[n] = sample.tMax;
            exits[n] = sample.exit;
            lane[n++] = k;
        }
        bool occluded[RenderScene::kPacketSize];
        ctx.scene.occludedPacket(shadow, tMin, tMax, n, occluded, stats, exits);
        for (int j = 0; j < n; ++j)
            visible[size_t(lane[j]) * lights + i] = occluded[j] ? 0 : 1;
    }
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
    const size_t lights = lighting.lights.size();
    std::vector<uint8_t> visible(RenderScene::kPacketSize * std::max<size_t>(lights, 1));
    // Packets are the frame's 4 x 2 blocks, whatever the tile, so a crop traces exactly the
    // whole frame's packets: packets and single rays agree to the bit today (PacketTests), and
    // this keeps crops exact even where a packet's traversal might decide otherwise. Pixels of
    // a block outside the tile ride along and are dropped.
    const int blockX0 = tile.x - tile.x % kBlockW, blockY0 = tile.y - tile.y % kBlockH;
    bool inTile[RenderScene::kPacketSize];
    for (int by = blockY0; by < tile.y + tile.height; by += kBlockH) {
        if (cancel && cancel->load(std::memory_order_relaxed))
            return false;
        for (int bx = blockX0; bx < tile.x + tile.width; bx += kBlockW)
            for (int s = pass.firstSample; s < pass.firstSample + pass.sampleCount; ++s) {
                int count = 0;
                for (int y = by; y < std::min(by + kBlockH, H); ++y)
                    for (int x = bx; x < std::min(bx + kBlockW, W); ++x) {
                        const glm::dvec2 p = samplePosition(x, y, s, n, job.settings.seed);
                        rays[count] = cameraRays.ray(x + p.x, y + p.y);
                        xs[count] = x;
                        ys[count] = y;
                        inTile[count] = x >= tile.x && x < tile.x + tile.width && y >= tile.y &&
                                        y < tile.y + tile.height;
                        ++count;
                    }
                scene.intersectPacket(rays, count, eps, kInfinity, hits, stats);
                traceShadowPackets(ctx, rays, hits, count, visible, stats);
                for (int k = 0; k < count; ++k) {
                    if (!inTile[k])
                        continue;
                    ++stats.primaryRays;
                    stats.primaryHits += hits[k] ? 1 : 0;
                    film.add(xs[k], ys[k],
                             glm::vec3(shade(ctx, rays[k], hits[k], stats, 0,
                                             visible.data() + size_t(k) * lights)));
                }
            }
    }
    return true;
}

} // namespace render
