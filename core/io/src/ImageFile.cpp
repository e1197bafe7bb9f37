#include "patchwork/io/ImageFile.h"

#include "ImageCodec.h"

#include "patchwork/io/AtomicFile.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/Lighting.h"

#include <QDir>
#include <QFileInfo>
#include <QLibrary>
#include <QStringList>

#include <cmath>
#include <cstdint>

namespace io {

namespace {

using detail::ImageLayout;
using detail::PixelType;

// Next to the installed programs first, then where this build put it.
QStringList codecCandidates() {
    const QString exeDir = QFileInfo(QStringLiteral("/proc/self/exe")).canonicalPath();
    return {QDir::cleanPath(exeDir + QStringLiteral("/" PATCHWORK_MODULE_DIR_FROM_BINDIR
                                                    "/patchwork-image-codec.so")),
            QStringLiteral(PATCHWORK_IMAGE_CODEC_BUILD_PATH)};
}

detail::ImageCodec& codec() {
    // Loaded once, kept for the life of the process (OpenImageIO keeps global state).
    static detail::ImageCodec* const loaded = [] {
        QStringList problems;
        for (const QString& candidate : codecCandidates()) {
            if (!QFileInfo::exists(candidate))
                continue;
            QLibrary library(candidate);
            if (auto entry = reinterpret_cast<PatchworkImageCodecEntry>(
                    library.resolve("patchworkImageCodec")))
                return entry();
            problems << library.errorString();
        }
        if (problems.isEmpty())
            problems << QStringLiteral("patchwork-image-codec.so is in none of: ") +
                            codecCandidates().join(QStringLiteral(", "));
        throw core::Error::io("images need the image codec module, which did not load: " +
                              problems.join(QStringLiteral("; ")).toStdString());
    }();
    return *loaded;
}

// `data` is given as `given` per channel; the file stores layout.stored.
void writePixels(const std::string& path, const ImageLayout& layout, PixelType given,
                 const void* data) {
    detail::ImageCodec& images = codec();
    writeThroughTemporary(path, [&](const std::string& temporary, std::string& problem) {
        problem = images.write(path, temporary, layout, given, data); // format from the real name
        return problem.empty();
    });
}

ImageLayout rgbLayout(int width, int height, PixelType stored, bool zip = false,
                      const ImagePlacement& placement = {}) {
    return {width, height, {"R", "G", "B"}, stored, zip, placement};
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
    writePixels(path, rgbLayout(width, height, PixelType::UInt8), PixelType::UInt8, rgb.data());
}

void writeImage(const std::string& path, const RgbImage& image) {
    writeImage(path, image, ImagePlacement{});
}

void writeImage(const std::string& path, const RgbImage& image, const ImagePlacement& placement) {
    const std::string ext = lowercaseExtension(path);
    const int W = image.width, H = image.height;
    if (ext == ".png") {
        const auto rgb = toSrgb8(image);
        writePixels(path, rgbLayout(W, H, PixelType::UInt8, false, placement), PixelType::UInt8, rgb.data());
    } else if (ext == ".tif" || ext == ".tiff") {
        const auto rgb = quantisedSrgb<uint16_t>(image, 65535.0);
        writePixels(path, rgbLayout(W, H, PixelType::UInt16, false, placement), PixelType::UInt16, rgb.data());
    } else if (ext == ".exr") {
        writePixels(path, rgbLayout(W, H, PixelType::Half, true, placement), PixelType::Float,
                    image.linear.data());
    } else {
        throw core::Error::badInput("unknown image type '" + ext + "' (use .png, .exr, .tif)",
                                    path);
    }
}

std::string StoredImage::attribute(const std::string& name) const {
    for (const auto& [key, value] : placement.attributes)
        if (key == name)
            return value;
    return {};
}

StoredImage readStoredImage(const std::string& path) {
    StoredImage image;
    const std::string problem = codec().readStored(path, image);
    if (!problem.empty())
        throw core::Error::io("cannot read the image (" + problem + ")", path);
    // TIFF keeps our attributes only in ImageDescription: "name=value;name=value".
    const std::string description = image.attribute("ImageDescription");
    size_t start = 0;
    while (start < description.size()) {
        const size_t end = std::min(description.find(';', start), description.size());
        const std::string pair = description.substr(start, end - start);
        const size_t equals = pair.find('=');
        if (equals != std::string::npos && image.attribute(pair.substr(0, equals)).empty())
            image.placement.attributes.push_back({pair.substr(0, equals), pair.substr(equals + 1)});
        start = end + 1;
    }
    return image;
}

void writeStoredImage(const std::string& path, const StoredImage& image) {
    std::vector<std::pair<std::string, std::string>> kept;
    for (const auto& a : image.placement.attributes)
        if (a.first.rfind("patchwork:", 0) == 0) // ours; the format's own are the writer's to set
            kept.push_back(a);
    ImagePlacement placement = image.placement;
    placement.attributes = kept;
    const ImageLayout layout{image.width, image.height, image.channelNames, image.stored,
                             lowercaseExtension(path) == ".exr", placement};
    writePixels(path, layout, PixelType::Float, image.pixels.data());
}

void writeExrChannels(const std::string& path, int width, int height,
                      const std::vector<Channel>& channels, const ImagePlacement& placement) {
    if (lowercaseExtension(path) != ".exr")
        throw core::Error::badInput("AOVs are written as EXR (.exr)", path);
    const int n = static_cast<int>(channels.size());
    ImageLayout layout{width, height, {}, PixelType::Float, true, placement};
    for (const auto& c : channels)
        layout.channelNames.push_back(c.name);
    std::vector<float> interleaved(size_t(width) * height * n);
    for (size_t p = 0; p < size_t(width) * height; ++p)
        for (int c = 0; c < n; ++c)
            interleaved[p * n + c] = channels[c].values[p];
    writePixels(path, layout, PixelType::Float, interleaved.data());
}

Rgb8Image readRgb8(const std::string& path) {
    Rgb8Image image;
    const std::string problem = codec().readRgb8(path, image);
    if (!problem.empty())
        throw core::Error::io("cannot read the image (" + problem + ")", path);
    return image;
}

} // namespace io
