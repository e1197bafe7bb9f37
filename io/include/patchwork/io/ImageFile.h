#pragma once
// Image files through OpenImageIO: PNG (8-bit sRGB), TIFF (16-bit sRGB), EXR (half, linear).
// Every write is atomic; failures throw core::Error naming the path.
#include <cstdint>
#include <string>
#include <vector>

namespace io {

// Linear RGB, three floats a pixel, row by row from the top.
struct RgbImage {
    int width = 0, height = 0;
    std::vector<float> linear;
};

// The format follows the extension.
void writeImage(const std::string& path, const RgbImage& image);

// An EXR of float channels, each width * height values, row by row from the top.
struct Channel {
    std::string name;
    std::vector<float> values;
};
void writeExrChannels(const std::string& path, int width, int height,
                      const std::vector<Channel>& channels);

// 8-bit RGB pixels (row by row from the top) as PNG or TIFF.
void writeRgb8(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb);

// 8-bit sRGB of the image (for display and comparison).
std::vector<uint8_t> toSrgb8(const RgbImage& image);

// An image file read back as 8-bit RGB (for tests and baseline comparisons).
struct Rgb8Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb;
};
Rgb8Image readRgb8(const std::string& path);

} // namespace io
