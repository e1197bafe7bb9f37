#pragma once
// A frame split into independent tasks for a render farm: N near-square tiles in a grid, each a
// window of the frame that `RenderJob::crop` renders bit for bit as the whole frame would.
#include "patchwork/render/TileRenderer.h"

#include <optional>
#include <string>

namespace render {

// The grid of `count` tiles: columns x rows = count, as square as count allows (16: 4 x 4,
// 6: 3 x 2, 7: 7 x 1), wider than tall.
struct TileGrid {
    int columns = 1, rows = 1;
};
TileGrid tileGrid(int count);

// Tile `index` (0 .. count - 1, row by row from the top left) of a width x height frame: the
// columns' and rows' edges at floor(k width / columns), so the tiles cover the frame exactly
// once. Empty (width or height 0) when the frame is narrower than the grid.
PixelWindow tileWindow(int index, int count, int width, int height);

// "I/N" (as --tile takes it) -> {I, N}; nullopt when malformed or I is not in 0 .. N - 1.
std::optional<std::pair<int, int>> parseTileSpec(const std::string& text);

// The output name of frame `frame`: each run of '#' becomes the frame number, zero-padded to
// the run's length (out.####.exr, frame 7: out.0007.exr). Names without '#' are returned as is.
std::string frameFileName(const std::string& pattern, int frame);

} // namespace render
