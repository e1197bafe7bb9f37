#include "ImageOutput.h"

#include "FileOutput.h"
#include "Lighting.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace render {

namespace {

// Writes to a temporary name beside the target and renames it over, so a failure never leaves
// a half-written image in place of a good one.
std::string writePixels(const std::string& path, const OIIO::ImageSpec& spec, const void* data) {
    const std::string temporary = path + ".part" + lowercaseExtension(path);
    auto out = OIIO::ImageOutput::create(path);
    if (!out)
        return path + ": cannot write this image format (" + OIIO::geterror() + ")";
    if (!out->open(temporary, spec))
        return path + ": " + out->geterror();
    if (!out->write_image(spec.format, data)) {
        const std::string error = out->geterror();
        out->close();
        std::filesystem::remove(temporary);
        return path + ": " + error;
    }
    if (!out->close()) {
        std::filesystem::remove(temporary);
        return path + ": " + out->geterror();
    }
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        std::filesystem::remove(temporary);
        return path + ": " + ec.message();
    }
    return {};
}

} // namespace

std::vector<uint8_t> toSrgb8(const Film& film) {
    std::vector<uint8_t> rgb(size_t(film.width()) * film.height() * 3);
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
            const glm::vec3 c = film.pixel(x, y);
            for (int k = 0; k < 3; ++k)
                rgb[(size_t(y) * film.width() + x) * 3 + k] =
                    static_cast<uint8_t>(std::lround(linearToSrgb(c[k]) * 255.0));
        }
    return rgb;
}

std::string writeRgb8(const std::string& path, int width, int height,
                      const std::vector<uint8_t>& rgb) {
    return writePixels(path, OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8), rgb.data());
}

std::string writeImage(const std::string& path, const Film& film) {
    const std::string ext = lowercaseExtension(path);
    const int W = film.width(), H = film.height();
    if (ext == ".png") {
        const auto rgb = toSrgb8(film);
        return writePixels(path, OIIO::ImageSpec(W, H, 3, OIIO::TypeDesc::UINT8), rgb.data());
    }
    if (ext == ".tif" || ext == ".tiff") {
        std::vector<uint16_t> rgb(size_t(W) * H * 3);
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const glm::vec3 c = film.pixel(x, y);
                for (int k = 0; k < 3; ++k)
                    rgb[(size_t(y) * W + x) * 3 + k] =
                        static_cast<uint16_t>(std::lround(linearToSrgb(c[k]) * 65535.0));
            }
        return writePixels(path, OIIO::ImageSpec(W, H, 3, OIIO::TypeDesc::UINT16), rgb.data());
    }
    if (ext == ".exr") {
        std::vector<float> rgb(size_t(W) * H * 3);
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const glm::vec3 c = film.pixel(x, y);
                for (int k = 0; k < 3; ++k)
                    rgb[(size_t(y) * W + x) * 3 + k] = c[k];
            }
        OIIO::ImageSpec spec(W, H, 3, OIIO::TypeDesc::HALF);
        spec.attribute("compression", "zip");
        // Data given as float, stored as half.
        const std::string temporary = path + ".part.exr";
        auto out = OIIO::ImageOutput::create(path);
        if (!out)
            return path + ": cannot write EXR (" + OIIO::geterror() + ")";
        if (!out->open(temporary, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, rgb.data()) ||
            !out->close()) {
            const std::string error = out->geterror();
            std::filesystem::remove(temporary);
            return path + ": " + error;
        }
        std::error_code ec;
        std::filesystem::rename(temporary, path, ec);
        return ec ? path + ": " + ec.message() : std::string();
    }
    return path + ": unknown image type '" + ext + "' (use .png, .exr, .tif)";
}

std::string writeExrChannels(const std::string& path, int width, int height,
                             const std::vector<Channel>& channels) {
    if (lowercaseExtension(path) != ".exr")
        return path + ": AOVs are written as EXR (.exr)";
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
    return writePixels(path, spec, interleaved.data());
}

} // namespace render
