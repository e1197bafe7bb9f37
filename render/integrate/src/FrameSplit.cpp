#include "patchwork/render/FrameSplit.h"

#include <cmath>
#include <cstdlib>

namespace render {

TileGrid tileGrid(int count) {
    count = std::max(1, count);
    int rows = static_cast<int>(std::floor(std::sqrt(double(count))));
    while (count % rows != 0)
        --rows;
    return {count / rows, rows};
}

PixelWindow tileWindow(int index, int count, int width, int height) {
    const TileGrid grid = tileGrid(count);
    const int column = index % grid.columns, row = index / grid.columns;
    auto edge = [](int k, int size, int parts) { return int((long long)k * size / parts); };
    const int x0 = edge(column, width, grid.columns), x1 = edge(column + 1, width, grid.columns);
    const int y0 = edge(row, height, grid.rows), y1 = edge(row + 1, height, grid.rows);
    return {x0, y0, x1 - x0, y1 - y0};
}

std::optional<std::pair<int, int>> parseTileSpec(const std::string& text) {
    const size_t slash = text.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == text.size())
        return std::nullopt;
    char* end = nullptr;
    const long i = std::strtol(text.c_str(), &end, 10);
    if (end != text.c_str() + slash)
        return std::nullopt;
    const long n = std::strtol(text.c_str() + slash + 1, &end, 10);
    if (*end != '\0' || n < 1 || n > 1 << 20 || i < 0 || i >= n)
        return std::nullopt;
    return std::pair{int(i), int(n)};
}

std::string frameFileName(const std::string& pattern, int frame) {
    std::string out;
    for (size_t k = 0; k < pattern.size();) {
        if (pattern[k] != '#') {
            out += pattern[k++];
            continue;
        }
        size_t run = 0;
        while (k + run < pattern.size() && pattern[k + run] == '#')
            ++run;
        std::string number = std::to_string(frame);
        if (number.size() < run)
            number.insert(0, run - number.size(), '0');
        out += number;
        k += run;
    }
    return out;
}

} // namespace render
