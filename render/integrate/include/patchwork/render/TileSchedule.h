#pragma once
// Tiles (16 to 32 px, at least 8 per thread, centre first) and progressive passes.
#include <glm/vec2.hpp>

#include <cstdint>
#include <vector>

namespace render {

struct Tile {
    int x, y, width, height;
};

std::vector<Tile> makeTiles(int width, int height, int threads);

struct Pass {
    int index;
    int blockSize;   // 1: every pixel; > 1: coarse preview, one ray per block x block
    int firstSample; // samples [firstSample, firstSample + sampleCount) of each pixel
    int sampleCount;
};

// A coarse preview (when asked), then 1 sample per pixel, then doubling up to the target.
std::vector<Pass> makePasses(int samplesPerPixel, bool preview);

// Position of sample `s` of `n` in pixel (x, y), in [0,1)^2: the centre for n = 1, otherwise
// jittered in a stratified grid, the jitter drawn from `seed` (0: the default sequence).
// Depends only on its arguments, so any thread count, tile layout or machine gives the same
// picture.
glm::dvec2 samplePosition(int x, int y, int s, int n, uint32_t seed = 0);

// The tiles of a window of the frame (makeTiles over the window, placed at its corner).
std::vector<Tile> makeTiles(const Tile& window, int threads);

} // namespace render
