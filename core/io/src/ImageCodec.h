#pragma once
// The seam between io and OpenImageIO. OpenImageIO drags in some 240 shared libraries (OpenCV,
// FFmpeg, GDAL, ...) whose symbol binding costs every process half a second at start, so it
// lives in a module (patchwork-image-codec) that ImageFile.cpp loads on the first image read
// or write: `info`, `eval`, `convert` and the editor start without it. Module and host come
// from the same build, so the interface is plain C++.
#include "patchwork/io/ImageFile.h"

#include <string>
#include <vector>

namespace io::detail {

using PixelType = io::PixelType;

struct ImageLayout {
    int width = 0, height = 0;
    std::vector<std::string> channelNames; // their count is the number of channels
    PixelType stored = PixelType::UInt8;
    bool zipCompression = false;
    ImagePlacement placement; // a crop's place in its frame, and string metadata
};

class ImageCodec {
public:
    // Writes interleaved pixels (`given` per channel) into `file` in the format that `formatPath`'s
    // extension names. Returns the problem, or an empty string when the file is complete.
    virtual std::string write(const std::string& formatPath, const std::string& file,
                              const ImageLayout& layout, PixelType given, const void* data) = 0;
    // The first three channels as 8-bit values; returns the problem or an empty string.
    virtual std::string readRgb8(const std::string& path, Rgb8Image& image) = 0;
    // Every channel as stored (no colour conversion), its placement and string metadata.
    virtual std::string readStored(const std::string& path, StoredImage& image) = 0;

protected:
    ~ImageCodec() = default;
};

} // namespace io::detail

// The module's one entry point.
extern "C" io::detail::ImageCodec* patchworkImageCodec();
using PatchworkImageCodecEntry = io::detail::ImageCodec* (*)();
