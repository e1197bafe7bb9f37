#include "patchwork/io/ImageFile.h"

#include "patchwork/io/AtomicFile.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/Lighting.h"

#include <OpenImageIO/imageio.h>

#include <cmath>

namespace io {

namespace {

// `data` is given as `given` per channel; the file stores spec.format.
void writePixels(const std::string& path, const OIIO::ImageSpec& spec, OIIO::TypeDesc given,
                 const void* data) {
    writeThroughTemporary(path, [&](const std::string& temporary, std::string& problem) {
        auto out = OIIO::ImageOutput::create(path); // the format follows the real name
        if (!out) {
            problem = "cannot write this image format (" + OIIO::geterror() + ")";
            return false;
        }
        if (!out->open(temporary, spec) || !out->write_image(given, data)) {
            problem = out->geterror();
            out->close();
            return false;
        }
        if (!out->close()) {
            problem = out->geterror();
            return false;
        }
        return true;
    });
}

template <class T> std::vector<T> quantisedSrgb(const RgbImage& image, double scale) {
    std::vector<T> out(image.linear.size());
    for (size_t i = 0; i < image.linear.size(); ++i)
        out[i] = static_cast<T>(std::lround(core::linearToSrgb(image.linear[i]) * scale));
    return out;
}

} // namespace

std::vector<uint8_t> toSrgb8(const RgbImage& image) {
    return quantisedSrgb<uint8_t>(image, 255.0);
}

void writeRgb8(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb) {
    writePixels(path, OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8),
                OIIO::TypeDesc::UINT8, rgb.data());
}

void writeImage(const std::string& path, const RgbImage& image) {
    const std::string ext = lowercaseExtension(path);
    const int W = image.width, H = image.height;
    if (ext == ".png") {
        writeRgb8(path, W, H, toSrgb8(image));
    } else if (ext == ".tif" || ext == ".tiff") {
        const auto rgb = quantisedSrgb<uint16_t>(image, 65535.0);
        writePixels(path, OIIO::ImageSpec(W, H, 3, OIIO::TypeDesc::UINT16),
                    OIIO::TypeDesc::UINT16, rgb.data());
    } else if (ext == ".exr") {
        OIIO::ImageSpec spec(W, H, 3, OIIO::TypeDesc::HALF);
        spec.attribute("compression", "zip");
        writePixels(path, spec, OIIO::TypeDesc::FLOAT, image.linear.data());
    } else {
        throw core::Error::badInput("unknown image type '" + ext + "' (use .png, .exr, .tif)",
                                    path);
    }
}

void writeExrChannels(const std::string& path, int width, int height,
                      const std::vector<Channel>& channels) {
    if (lowercaseExtension(path) != ".exr")
        throw core::Error::badInput("AOVs are written as EXR (.exr)", path);
    const int n = static_cast<int>(channels.size());
    OIIO::ImageSpec spec(width, height, n, OIIO::TypeDesc::FLOAT);
    spec.channelnames.clear();
    for (const auto& c : channels)
        spec.channelnames.push_back(c.name);
    spec.attribute("compression", "zip");
    std::vector<float> interleaved(size_t(width) * height * n);
    for (size_t p = 0; p < size_t(width) * height; ++p)
        for (int c = 0; c < n; ++c)
            interleaved[p * n + c] = channels[c].values[p];
    writePixels(path, spec, OIIO::TypeDesc::FLOAT, interleaved.data());
}

Rgb8Image readRgb8(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in)
        throw core::Error::io("cannot read the image (" + OIIO::geterror() + ")", path);
    const OIIO::ImageSpec& spec = in->spec();
    Rgb8Image image{spec.width, spec.height, {}};
    image.rgb.resize(size_t(spec.width) * spec.height * 3);
    const bool ok = in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, image.rgb.data());
    const std::string problem = ok ? std::string() : in->geterror();
    in->close();
    if (!ok)
        throw core::Error::io("cannot read the image (" + problem + ")", path);
    return image;
}

} // namespace io
