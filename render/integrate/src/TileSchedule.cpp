#include "patchwork/render/TileSchedule.h"

#include <algorithm>
#include <cmath>

namespace render {

std::vector<Tile> makeTiles(int width, int height, int threads) {
    threads = std::max(1, threads);
    int size = 32;
    auto count = [&](int s) { return ((width + s - 1) / s) * ((height + s - 1) / s); };
    if (count(size) < 8 * threads)
        size = 16; // small images: still several tiles per thread
    std::vector<Tile> tiles;
    for (int y = 0; y < height; y += size)
        for (int x = 0; x < width; x += size)
            tiles.push_back({x, y, std::min(size, width - x), std::min(size, height - y)});
    const double cx = 0.5 * width, cy = 0.5 * height;
    auto distance = [&](const Tile& t) {
        const double dx = t.x + 0.5 * t.width - cx, dy = t.y + 0.5 * t.height - cy;
        return dx * dx + dy * dy;
    };
    std::stable_sort(tiles.begin(), tiles.end(),
                     [&](const Tile& a, const Tile& b) { return distance(a) < distance(b); });
    return tiles;
}

std::vector<Tile> makeTiles(const Tile& window, int threads) {
    std::vector<Tile> tiles = makeTiles(window.width, window.height, threads);
    for (Tile& t : tiles)
        t.x += window.x, t.y += window.y;
    return tiles;
}

std::vector<Pass> makePasses(int samplesPerPixel, bool preview) {
    std::vector<Pass> passes;
    if (preview)
        passes.push_back({0, 8, 0, 1});
    int done = 0, next = 1;
    while (done < samplesPerPixel) {
        const int count = std::min(next, samplesPerPixel - done);
        passes.push_back({static_cast<int>(passes.size()), 1, done, count});
        done += count;
        next = done; // 1, 1, 2, 4, 8, ...
    }
    return passes;
}

namespace {
// A well-mixed 32-bit hash (lowbias32), for reproducible jitter.
uint32_t hash(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}
double unit(uint32_t h) {
    return (h >> 8) * (1.0 / 16777216.0);
}
} // namespace

glm::dvec2 samplePosition(int x, int y, int s, int n, uint32_t sceneSeed) {
    if (n <= 1)
        return {0.5, 0.5};
    const int columns = static_cast<int>(std::ceil(std::sqrt(double(n))));
    const int rows = (n + columns - 1) / columns;
    const uint32_t mixed = sceneSeed ? hash(sceneSeed ^ 0x85ebca6bu) : 0u;
    const uint32_t h = hash(uint32_t(x) * 73856093u ^ hash(uint32_t(y) * 19349663u) ^
                            hash(uint32_t(s) + 0x9e3779b9u) ^ mixed);
    const double jx = unit(h), jy = unit(hash(h));
    return {((s % columns) + jx) / columns, ((s / columns) + jy) / rows};
}

} // namespace render
