#pragma once
// Image files through OpenImageIO: PNG (8-bit sRGB), TIFF (16-bit sRGB), EXR (half, linear).
#include "Film.h"

#include <string>
#include <vector>

namespace render {

// Writes the film; the format follows the extension. Returns an empty string on success, or
// the reason it failed (naming the path).
std::string writeImage(const std::string& path, const Film& film);

// An EXR of float channels, each width * height values, row by row from the top.
struct Channel {
    std::string name;
    std::vector<float> values;
};
std::string writeExrChannels(const std::string& path, int width, int height,
                             const std::vector<Channel>& channels);

// 8-bit RGB pixels (row by row from the top) as PNG or TIFF, atomically.
std::string writeRgb8(const std::string& path, int width, int height,
                      const std::vector<uint8_t>& rgb);

// 8-bit sRGB RGB pixels of the film, row by row from the top (for display and comparison).
std::vector<uint8_t> toSrgb8(const Film& film);

} // namespace render
