#include "Commands.h"

#include "patchwork/core/Curvature.h"
#include "patchwork/render/Analysis.h"

#include "Arguments.h"

#include "patchwork/core/S3dReader.h"
#include "patchwork/core/Text.h"
#include "patchwork/render/BezierBatch.h"
#include "patchwork/render/BlockingRender.h"
#include "patchwork/render/FrameSplit.h"
#include "patchwork/io/ImageFile.h"

#include <QCryptographicHash>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>
#include <unistd.h>

namespace cli {

namespace {

// One ray through each pixel centre of the job's window: distance, patch index, parameters,
// unit normal, curvature.
void writeAov(const std::string& path, const render::RenderScene& scene,
              const render::RenderJob& job, const io::ImagePlacement& placement) {
    const render::PixelWindow w = job.window();
    const size_t n = size_t(w.width) * w.height;
    std::vector<io::Channel> ch = {{"Z", std::vector<float>(n)},  {"id", std::vector<float>(n)},
                                       {"u", std::vector<float>(n)},  {"v", std::vector<float>(n)},
                                       {"Nx", std::vector<float>(n)}, {"Ny", std::vector<float>(n)},
                                       {"Nz", std::vector<float>(n)}, {"K", std::vector<float>(n)},
                                       {"H", std::vector<float>(n)}};
    render::RayStats stats;
    for (int y = w.y; y < w.y + w.height; ++y)
        for (int x = w.x; x < w.x + w.width; ++x) {
            const size_t i = size_t(y - w.y) * w.width + (x - w.x);
            const core::Ray ray = job.camera.ray(x + 0.5, y + 0.5, job.width, job.height);
            const auto hit =
                scene.intersect(ray, 0, std::numeric_limits<double>::infinity(), stats);
            ch[0].values[i] = hit ? float(hit->t) : std::numeric_limits<float>::infinity();
            ch[1].values[i] = hit ? float(hit->patchIndex) : -1.0f;
            ch[2].values[i] = hit && hit->patchIndex >= 0 ? float(hit->u) : 0.0f;
            ch[3].values[i] = hit && hit->patchIndex >= 0 ? float(hit->v) : 0.0f;
            for (int k = 0; k < 3; ++k)
                ch[4 + k].values[i] = hit ? float(hit->normal[k]) : 0.0f;
            // Exact curvature at the hit (docs/analysis.md: signs towards Su x Sv).
            const core::Curvature c = hit ? render::curvatureAt(scene, *hit, job.settings.geometry.evaluator)
                                          : core::Curvature{};
            ch[7].values[i] = float(c.gaussian);
            ch[8].values[i] = float(c.mean);
        }
    io::writeExrChannels(path, w.width, w.height, ch, placement);
}

// "X,Y,W,H" inside the frame.
render::PixelWindow parseCrop(const QString& text, int width, int height) {
    const QStringList parts = text.split(',');
    bool ok = parts.size() == 4;
    int v[4] = {};
    for (int k = 0; ok && k < 4; ++k)
        v[k] = parts[k].trimmed().toInt(&ok);
    if (!ok)
        throw core::Error::usage("--crop takes X,Y,W,H (four whole numbers, pixels)", "--crop");
    const render::PixelWindow crop{v[0], v[1], v[2], v[3]};
    if (crop.x < 0 || crop.y < 0 || crop.width < 1 || crop.height < 1 ||
        crop.x + crop.width > width || crop.y + crop.height > height)
        throw core::Error::usage(core::cat("--crop ", text.toStdString(), " is not inside the ",
                                           width, " x ", height, " frame"),
                                 "--crop");
    return crop;
}

// What decides every pixel, in words: two renders with equal strings (and equal scene files)
// give identical pixels, so tiles agree when their hashes do.
std::string settingsText(const render::RenderJob& job, int frame, int frames) {
    const auto& g = job.settings.geometry;
    // (commas: ImageDescription keeps attributes as name=value pairs separated by ';')
    return core::cat("patchwork ", PATCHWORK_VERSION, ", method ", render::toString(g.method),
                     ", evaluator ", core::toString(g.evaluator), ", frame ", job.width, "x",
                     job.height, ", spp ", job.settings.samplesPerPixel, ", seed ",
                     job.settings.seed, ", tess ", g.tessellationLevel, ", flatness ",
                     g.subdivision.flatness, ", depth ", g.subdivision.maxDepth, ", tolerance ",
                     g.newtonTolerance, ", turntable ", frames, " frame ", frame);
}

std::string renderHash(const QString& scenePath, const std::string& settings) {
    QFile file(scenePath);
    if (!file.open(QIODevice::ReadOnly))
        throw core::Error::io("cannot read the scene again to hash it", scenePath.toStdString());
    QCryptographicHash hash(QCryptographicHash::Sha256);
    hash.addData(file.readAll());
    hash.addData(QByteArray::fromStdString(settings));
    return hash.result().toHex().toStdString();
}

} // namespace

int runRender(const QStringList& args) {
    const render::RenderSettings defaults;
    const auto& geometry = defaults.geometry;
    const auto number = [](auto v) { return QString::number(v); };
    Arguments arguments("render", "Ray-trace an s3d scene from its camera.");
    arguments.positional("FILE", "s3d scene");
    arguments.options({
        {{"o", "output"}, "Image to write: .png, .exr or .tif.", "OUT"},
        {"method",
         Arguments::withDefault("direct, tessellated or reference (the slow, independent truth)",
                                QString::fromUtf8(render::toString(geometry.method))),
         "M", QString::fromUtf8(render::toString(geometry.method))},
        evaluatorOption(),
        {"size",
         QStringLiteral("Image size (default: the scene's render size, else %1x%2).")
             .arg(render::kDefaultWidth)
             .arg(render::kDefaultHeight),
         "WxH", QStringLiteral("%1x%2").arg(render::kDefaultWidth).arg(render::kDefaultHeight)},
        {"spp", Arguments::withDefault("Samples per pixel", number(defaults.samplesPerPixel)), "N",
         number(defaults.samplesPerPixel)},
        {"threads", "Worker threads (default: one per core).", "N", number(defaults.threads)},
        {"tess",
         Arguments::withDefault("Tessellation steps per knot span",
                                number(geometry.tessellationLevel)),
         "N", number(geometry.tessellationLevel)},
        {"flatness",
         Arguments::withDefault("Subdivision flatness threshold",
                                number(geometry.subdivision.flatness)),
         "F", number(geometry.subdivision.flatness)},
        {"max-depth",
         Arguments::withDefault("Subdivision depth bound", number(geometry.subdivision.maxDepth)),
         "D", number(geometry.subdivision.maxDepth)},
        {"tolerance",
         QStringLiteral("Newton tolerance in world units (default: %1 of the scene size).")
             .arg(render::kNewtonToleranceFraction),
         "T", number(geometry.newtonTolerance)},
        {"aov", "Also write an EXR with Z, id, u, v, Nx, Ny, Nz, K, H per pixel centre.", "AOV.exr"},
        {"shade",
         "Analysis instead of lighting, from the exact surface: gaussian, mean, k1, k2 (curvature, "
         "blue - white - red), zebra, isophote, normal.",
         "MODE"},
        {"range", "Curvature shown at full colour (default: the 98th percentile of |value|).", "R"},
        {"stripes", "Zebra and isophote bands (default 12).", "N"},
        {"stats", "Print one JSON object of statistics to stdout."},
        {"seed", "Seed of the samples' jitter (spp > 1; default 0). Equal seeds, equal pixels.", "S"},
        {"crop", "Render only this window of the frame, in pixels (EXR: its data window).", "X,Y,W,H"},
        {"tile", "Render tile I of N equal tiles (0 .. N-1, row by row from the top left).", "I/N"},
        {"turntable", "The camera orbits its target about its up axis in N frames.", "N"},
        {"frame", "Frame K of the turntable (0 .. N-1); '#' runs in OUT become K, zero-padded.", "K"},
    });
    if (!arguments.parse(args))
        return kSuccess;
    const std::string out = arguments.required("output", "-o OUT").toStdString();

    const QString path = arguments.file(0);
    auto scene = std::make_shared<const core::Scene>(loadScene(path));
    render::RenderJob job;
    auto& settings = job.settings;
    settings.geometry.method = arguments.method();
    settings.geometry.evaluator = arguments.evaluator();
    std::tie(job.width, job.height) = arguments.size("size", render::kMaxImageSide);
    if (!arguments.isSet("size") && scene->renderSize) // the size the scene was saved with
        std::tie(job.width, job.height) = std::pair{scene->renderSize->width, scene->renderSize->height};
    settings.samplesPerPixel = arguments.integer("spp", 1, render::kMaxSamplesPerPixel);
    settings.threads = arguments.integer("threads", 0, render::kMaxThreads);
    settings.geometry.tessellationLevel =
        arguments.integer("tess", 1, render::kMaxTessellationLevel);
    settings.geometry.subdivision.flatness = arguments.number("flatness", -1, 1);
    settings.geometry.subdivision.maxDepth =
        arguments.integer("max-depth", 1, render::kMaxSubdivisionDepth);
    settings.geometry.newtonTolerance = arguments.number("tolerance", 0, 1e30);

    if (arguments.isSet("seed"))
        settings.seed = uint32_t(arguments.number("seed", 0, 4294967295.0));
    std::string tileName; // "I/N" of --tile, kept in the file so stitch can name a missing one
    if (arguments.isSet("crop") && arguments.isSet("tile"))
        throw core::Error::usage("give --crop or --tile, not both", "--tile");
    if (arguments.isSet("crop"))
        job.crop = parseCrop(arguments.value("crop"), job.width, job.height);
    if (arguments.isSet("tile")) {
        const auto tile = render::parseTileSpec(arguments.value("tile").toStdString());
        if (!tile)
            throw core::Error::usage("--tile takes I/N with 0 <= I < N (0/16 is the first of 16)",
                                     "--tile");
        job.crop = render::tileWindow(tile->first, tile->second, job.width, job.height);
        tileName = arguments.value("tile").toStdString();
        if (job.crop->width < 1 || job.crop->height < 1)
            throw core::Error::usage(core::cat("a ", job.width, " x ", job.height,
                                               " frame has no room for ", tile->second, " tiles"),
                                     "--tile");
    }
    if (arguments.isSet("frame") && !arguments.isSet("turntable"))
        throw core::Error::usage("--frame K needs --turntable N (the frames of the orbit)", "--frame");
    const int frames = arguments.isSet("turntable") ? arguments.integer("turntable", 1, 1000000) : 0;
    const int frame = frames ? (arguments.isSet("frame") ? arguments.integer("frame", 0, frames - 1) : 0) : 0;
    const std::string output = frames ? render::frameFileName(out, frame) : out;
    const std::string aov = !arguments.isSet("aov") ? std::string()
                            : frames ? render::frameFileName(arguments.value("aov").toStdString(), frame)
                                     : arguments.value("aov").toStdString();
    if (job.crop && arguments.isSet("shade"))
        throw core::Error::usage("--shade renders whole frames (its colour range is the frame's)",
                                 "--crop");

    job.camera = scene->effectiveCamera(double(job.width) / job.height);
    if (frames)
        job.camera = core::turntable(job.camera, frame, frames);
    const render::RenderScene renderScene(scene, settings.geometry);
    // Where the pixels sit in the frame and what made them, for stitching and for compositors.
    const render::PixelWindow window = job.window();
    const std::string words = settingsText(job, frame, frames);
    io::ImagePlacement placement{window.x, window.y, job.width, job.height,
                                 {{"patchwork:crop", core::cat(window.x, ",", window.y, ",",
                                                               window.width, ",", window.height)},
                                  {"patchwork:frame", core::cat(job.width, ",", job.height)},
                                  {"patchwork:render", renderHash(path, words)},
                                  {"patchwork:settings", words}}};
    if (!tileName.empty())
        placement.attributes.push_back({"patchwork:tile", tileName});
    // The instruction set the direct method's SIMD ran on: nodes that choose different ones
    // may round differently in the last bit, so stitch refuses to mix them.
    placement.attributes.push_back({"patchwork:simd", render::bezierBatchTarget()});

    if (arguments.isSet("shade")) {
        const auto mode = render::analysisFromString(arguments.value("shade").toStdString());
        if (!mode)
            throw core::Error::usage("--shade takes gaussian, mean, k1, k2, zebra, isophote or normal",
                                     "--shade");
        render::AnalysisSettings analysis;
        analysis.mode = *mode;
        if (arguments.isSet("range"))
            analysis.range = arguments.number("range", 1e-300, 1e300);
        if (arguments.isSet("stripes"))
            analysis.stripes = arguments.integer("stripes", 1, 1000);
        const render::AnalysisImage shaded = render::renderAnalysis(renderScene, job, analysis);
        io::writeImage(output, shaded.image);
        if (render::isCurvature(*mode))
            std::printf("%s curvature: white 0, full red +%.6g, full blue -%.6g (%s), %zu pixels on patches\n",
                        arguments.value("shade").toUtf8().constData(), shaded.range, shaded.range,
                        analysis.range > 0 ? "--range" : "98th percentile of |value|", shaded.hits);
        if (arguments.isSet("aov"))
            writeAov(aov, renderScene, job, placement);
        return kSuccess;
    }
    const bool terminal = isatty(fileno(stderr));
    const render::RenderResult result = render::renderBlocking(renderScene, job, [&](double f) {
        if (terminal)
            std::fprintf(stderr, "\rrendering %3d%%", static_cast<int>(std::lround(f * 100)));
    });
    if (terminal)
        std::fputs("\n", stderr);
    io::writeImage(output, render::toImage(result.film), placement);
    if (arguments.isSet("aov"))
        writeAov(aov, renderScene, job, placement);
    if (arguments.isSet("stats")) {
        const auto& s = result.stats;
        QJsonObject o{{"method", QString::fromUtf8(render::toString(settings.geometry.method))},
                      {"evaluator", QString::fromUtf8(core::toString(settings.geometry.evaluator))},
                      {"width", job.width},
                      {"height", job.height},
                      {"crop", QString::fromStdString(placement.attributes[0].second)},
                      {"output", QString::fromStdString(output)},
                      {"spp", settings.samplesPerPixel},
                      {"threads", render::effectiveThreads(settings.threads)},
                      {"seconds", s.seconds},
                      {"build_seconds", s.buildSeconds},
                      {"rays", static_cast<qint64>(s.rays.rays)},
                      {"rays_per_second", s.raysPerSecond()},
                      {"hit_fraction", s.hitFraction()},
                      {"mean_newton_iterations", s.meanNewtonIterations()},
                      {"newton_failures", static_cast<qint64>(s.rays.newtonFailures)},
                      {"newton_calls", static_cast<qint64>(s.rays.newtonCalls)},
                      {"boxes", static_cast<qint64>(s.boxes)},
                      {"triangles", static_cast<qint64>(s.triangles)}};
        std::fputs(QJsonDocument(o).toJson(QJsonDocument::Compact).constData(), stdout);
        std::fputs("\n", stdout);
    }
    return kSuccess;
}

} // namespace cli
