#pragma once
// Image files through OpenImageIO: PNG (8-bit sRGB), TIFF (16-bit sRGB), EXR (half, linear).
// Every write is atomic; failures throw core::Error naming the path.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace io {

// Linear RGB, three floats a pixel, row by row from the top.
struct RgbImage {
    int width = 0, height = 0;
    std::vector<float> linear;
};

// Where an image sits in a larger frame (a crop: the pixel data's top-left corner and the
// frame's size, 0 meaning the image's own), and string metadata to carry along. EXR stores
// the crop as its data window inside the display window; every format also keeps the
// attributes (PNG as text chunks; TIFF, which drops unknown attributes, in ImageDescription as
// "name=value" pairs separated by ';').
struct ImagePlacement {
    int x = 0, y = 0;
    int fullWidth = 0, fullHeight = 0;
    std::vector<std::pair<std::string, std::string>> attributes;
};

// The format follows the extension.
void writeImage(const std::string& path, const RgbImage& image);
void writeImage(const std::string& path, const RgbImage& image, const ImagePlacement& placement);

enum class PixelType { UInt8, UInt16, Half, Float };

// An image file's pixels as stored (8-bit and 16-bit as their integer values scaled to [0, 1],
// no colour conversion), so a copy written back in the same type is bit-identical.
struct StoredImage {
    int width = 0, height = 0;
    std::vector<std::string> channelNames;
    PixelType stored = PixelType::UInt8;
    std::vector<float> pixels; // interleaved, row by row from the top
    ImagePlacement placement;  // the attributes found (those of ImageDescription's pairs too)
    std::string attribute(const std::string& name) const; // empty when absent
};
StoredImage readStoredImage(const std::string& path);
// Writes it in its stored type, in the format of `path`'s extension (EXR compressed).
void writeStoredImage(const std::string& path, const StoredImage& image);

// An EXR of float channels, each width * height values, row by row from the top.
struct Channel {
    std::string name;
    std::vector<float> values;
};
void writeExrChannels(const std::string& path, int width, int height,
                      const std::vector<Channel>& channels, const ImagePlacement& placement = {});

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
