// The image codec module: OpenImageIO behind io::detail::ImageCodec (see ImageCodec.h).
#include "ImageCodec.h"

#include <OpenImageIO/imageio.h>

namespace {

OIIO::TypeDesc typeOf(io::detail::PixelType type) {
    switch (type) {
    case io::detail::PixelType::UInt8: return OIIO::TypeDesc::UINT8;
    case io::detail::PixelType::UInt16: return OIIO::TypeDesc::UINT16;
    case io::detail::PixelType::Half: return OIIO::TypeDesc::HALF;
    case io::detail::PixelType::Float: return OIIO::TypeDesc::FLOAT;
    }
    return OIIO::TypeDesc::UNKNOWN;
}

class OiioCodec final : public io::detail::ImageCodec {
public:
    std::string write(const std::string& formatPath, const std::string& file,
                      const io::detail::ImageLayout& layout, io::detail::PixelType given,
                      const void* data) override {
        OIIO::ImageSpec spec(layout.width, layout.height,
                             static_cast<int>(layout.channelNames.size()), typeOf(layout.stored));
        spec.channelnames = layout.channelNames;
        if (layout.zipCompression)
            spec.attribute("compression", "zip");
        const io::ImagePlacement& place = layout.placement;
        spec.x = place.x;
        spec.y = place.y;
        spec.full_x = spec.full_y = 0;
        spec.full_width = place.fullWidth > 0 ? place.fullWidth : layout.width;
        spec.full_height = place.fullHeight > 0 ? place.fullHeight : layout.height;
        std::string description;
        for (const auto& [name, value] : place.attributes) {
            spec.attribute(name, value);
            description += (description.empty() ? "" : ";") + name + "=" + value;
        }
        if (!description.empty())
            spec.attribute("ImageDescription", description);
        auto out = OIIO::ImageOutput::create(formatPath);
        if (!out)
            return "cannot write this image format (" + OIIO::geterror() + ")";
        if (!out->open(file, spec) || !out->write_image(typeOf(given), data)) {
            const std::string problem = out->geterror();
            out->close();
            return problem.empty() ? "the image could not be written" : problem;
        }
        if (!out->close())
            return out->geterror();
        return {};
    }

    std::string readRgb8(const std::string& path, io::Rgb8Image& image) override {
        auto in = OIIO::ImageInput::open(path);
        if (!in)
            return OIIO::geterror();
        const OIIO::ImageSpec& spec = in->spec();
        image = {spec.width, spec.height, {}};
        image.rgb.resize(size_t(spec.width) * spec.height * 3);
        const bool ok = in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, image.rgb.data());
        const std::string problem = ok ? std::string() : in->geterror();
        in->close();
        return ok || !problem.empty() ? problem : "the image could not be read";
    }

    std::string readStored(const std::string& path, io::StoredImage& image) override {
        auto in = OIIO::ImageInput::open(path);
        if (!in)
            return OIIO::geterror();
        const OIIO::ImageSpec& spec = in->spec();
        image = {};
        image.width = spec.width;
        image.height = spec.height;
        image.channelNames = spec.channelnames;
        const OIIO::TypeDesc f = spec.format;
        image.stored = f == OIIO::TypeDesc::UINT8    ? io::PixelType::UInt8
                       : f == OIIO::TypeDesc::UINT16 ? io::PixelType::UInt16
                       : f == OIIO::TypeDesc::HALF   ? io::PixelType::Half
                                                     : io::PixelType::Float;
        image.placement.x = spec.x;
        image.placement.y = spec.y;
        image.placement.fullWidth = spec.full_width;
        image.placement.fullHeight = spec.full_height;
        for (const OIIO::ParamValue& p : spec.extra_attribs)
            if (p.type() == OIIO::TypeDesc::STRING)
                image.placement.attributes.push_back({p.name().string(), p.get_string()});
        image.pixels.resize(size_t(spec.width) * spec.height * spec.nchannels);
        const bool ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data());
        const std::string problem = ok ? std::string() : in->geterror();
        in->close();
        return ok || !problem.empty() ? problem : "the image could not be read";
    }
};

} // namespace

extern "C" __attribute__((visibility("default"))) io::detail::ImageCodec* patchworkImageCodec() {
    static OiioCodec codec;
    return &codec;
}
