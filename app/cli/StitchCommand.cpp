// patchwork-cli stitch: crops of one frame (render --crop / --tile) assembled into the frame,
// bit for bit as a single render would have written it, after checking that they come from
// the same scene and settings and cover the frame exactly once.
#include "Commands.h"

#include "Arguments.h"

#include "patchwork/core/Text.h"
#include "patchwork/io/AtomicFile.h"
#include "patchwork/io/ImageFile.h"
#include "patchwork/render/FrameSplit.h"

#include <cstdio>
#include <set>

namespace cli {

namespace {

struct Tile {
    std::string path;
    io::StoredImage image;
    int x = 0, y = 0, width = 0, height = 0;
};

std::string need(const io::StoredImage& image, const std::string& name, const std::string& path) {
    std::string value = image.attribute(name);
    if (value.empty())
        throw core::Error::badInput(core::cat("not a Patchwork render (no ", name,
                                              " in its metadata; render it with patchwork-cli "
                                              "render --crop or --tile)"),
                                    path);
    return value;
}

Tile readTile(const std::string& path) {
    Tile t{path, io::readStoredImage(path)};
    const std::string crop = need(t.image, "patchwork:crop", path);
    if (std::sscanf(crop.c_str(), "%d,%d,%d,%d", &t.x, &t.y, &t.width, &t.height) != 4 ||
        t.width != t.image.width || t.height != t.image.height)
        throw core::Error::badInput(core::cat("patchwork:crop '", crop, "' does not match its ",
                                              t.image.width, " x ", t.image.height, " pixels"),
                                    path);
    return t;
}

} // namespace

int runStitch(const QStringList& args) {
    Arguments arguments("stitch", "Assemble the crops or tiles of one frame into the frame.");
    arguments.positionals("TILE", "crops of the frame (render --crop or --tile), any order");
    arguments.options({{{"o", "output"}, "The frame to write, in the tiles' format.", "OUT"}});
    if (!arguments.parse(args))
        return kSuccess;
    const std::string out = arguments.required("output", "-o OUT").toStdString();
    std::vector<Tile> tiles;
    for (const QString& file : arguments.files())
        tiles.push_back(readTile(file.toStdString()));

    // One frame, one scene, one set of settings, one pixel format.
    const Tile& first = tiles.front();
    const std::string frame = need(first.image, "patchwork:frame", first.path);
    const std::string hash = need(first.image, "patchwork:render", first.path);
    int W = 0, H = 0;
    if (std::sscanf(frame.c_str(), "%d,%d", &W, &H) != 2 || W < 1 || H < 1)
        throw core::Error::badInput("patchwork:frame '" + frame + "' is not W,H", first.path);
    for (const Tile& t : tiles) {
        if (need(t.image, "patchwork:frame", t.path) != frame)
            throw core::Error::badInput(core::cat("a crop of a ", t.image.attribute("patchwork:frame"),
                                                  " frame, not of ", frame, " as ", first.path),
                                        t.path);
        if (need(t.image, "patchwork:render", t.path) != hash) {
            const std::string mine = t.image.attribute("patchwork:settings"),
                              theirs = first.image.attribute("patchwork:settings");
            throw core::Error::badInput(
                mine == theirs
                    ? core::cat("rendered from another scene file than ", first.path,
                                " with the same settings (patchwork:render differs)")
                    : core::cat("rendered with other settings than ", first.path,
                                " (patchwork:render differs)\n  this:  ", mine, "\n  first: ", theirs),
                t.path);
        }
        if (t.image.attribute("patchwork:simd") != first.image.attribute("patchwork:simd"))
            throw core::Error::badInput(
                core::cat("rendered with ", t.image.attribute("patchwork:simd"), " SIMD, ", first.path,
                          " with ", first.image.attribute("patchwork:simd"),
                          ": different instruction sets may round differently in the last bit. "
                          "Render every tile on one kind of node (Slurm: --constraint)"),
                t.path);
        if (t.image.channelNames != first.image.channelNames || t.image.stored != first.image.stored ||
            io::lowercaseExtension(t.path) != io::lowercaseExtension(first.path))
            throw core::Error::badInput(core::cat("its pixel format differs from ", first.path), t.path);
        if (t.x < 0 || t.y < 0 || t.x + t.width > W || t.y + t.height > H)
            throw core::Error::badInput(core::cat("its crop lies outside the ", W, " x ", H, " frame"), t.path);
    }
    const std::string format = io::lowercaseExtension(first.path);
    if (io::lowercaseExtension(out) != format)
        throw core::Error::usage(core::cat("the tiles are ", format, ": write the frame as ", format,
                                           " too (convert it afterwards, e.g. with oiiotool)"),
                                 "-o");

    // Every pixel exactly once.
    std::vector<int> owner(size_t(W) * H, -1);
    for (size_t k = 0; k < tiles.size(); ++k) {
        const Tile& t = tiles[k];
        for (int y = t.y; y < t.y + t.height; ++y)
            for (int x = t.x; x < t.x + t.width; ++x) {
                int& o = owner[size_t(y) * W + x];
                if (o >= 0)
                    throw core::Error::badInput(core::cat("overlaps ", tiles[size_t(o)].path,
                                                          " at pixel ", x, ",", y,
                                                          " (each pixel must come from one tile)"),
                                                t.path);
                o = int(k);
            }
    }
    size_t missing = 0;
    int x0 = W, y0 = H, x1 = -1, y1 = -1;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            if (owner[size_t(y) * W + x] < 0) {
                ++missing;
                x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
            }
    if (missing) {
        // Tiles made by --tile I/N name the missing ones.
        std::string names;
        const auto spec = render::parseTileSpec(first.image.attribute("patchwork:tile"));
        if (spec) {
            std::set<std::string> present;
            for (const Tile& t : tiles)
                present.insert(t.image.attribute("patchwork:tile"));
            for (int i = 0; i < spec->second; ++i) {
                const std::string name = core::cat(i, "/", spec->second);
                if (!present.count(name))
                    names += (names.empty() ? "" : ", ") + name;
            }
        }
        throw core::Error::badInput(
            core::cat(missing, " pixel(s) of the ", W, " x ", H, " frame are in no tile (within x ",
                      x0, "..", x1, ", y ", y0, "..", y1, ")",
                      names.empty() ? std::string() : "; missing: --tile " + names),
            out);
    }

    io::StoredImage frameImage;
    frameImage.width = W;
    frameImage.height = H;
    frameImage.channelNames = first.image.channelNames;
    frameImage.stored = first.image.stored;
    const size_t channels = first.image.channelNames.size();
    frameImage.pixels.resize(size_t(W) * H * channels);
    for (const Tile& t : tiles)
        for (int y = 0; y < t.height; ++y)
            std::copy_n(t.image.pixels.begin() + long(size_t(y) * t.width * channels),
                        size_t(t.width) * channels,
                        frameImage.pixels.begin() + long((size_t(t.y + y) * W + t.x) * channels));
    frameImage.placement = {0, 0, W, H,
                            {{"patchwork:crop", core::cat("0,0,", W, ",", H)},
                             {"patchwork:frame", frame},
                             {"patchwork:render", hash},
                             {"patchwork:settings", first.image.attribute("patchwork:settings")},
                             {"patchwork:simd", first.image.attribute("patchwork:simd")}}};
    io::writeStoredImage(out, frameImage);
    std::printf("stitched %zu tile(s) into %s (%d x %d)\n", tiles.size(), out.c_str(), W, H);
    return kSuccess;
}

} // namespace cli
