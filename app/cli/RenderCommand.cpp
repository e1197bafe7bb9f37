#include "Commands.h"

#include "patchwork/core/Curvature.h"
#include "patchwork/render/Analysis.h"

#include "Arguments.h"

#include "patchwork/core/S3dReader.h"
#include "patchwork/core/Text.h"
#include "patchwork/render/BlockingRender.h"
#include "patchwork/io/ImageFile.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>
#include <unistd.h>

namespace cli {

namespace {

// One ray through each pixel centre: distance, patch index, parameters, unit normal.
void writeAov(const std::string& path, const render::RenderScene& scene,
              const render::RenderJob& job) {
    const size_t n = size_t(job.width) * job.height;
    std::vector<io::Channel> ch = {{"Z", std::vector<float>(n)},  {"id", std::vector<float>(n)},
                                       {"u", std::vector<float>(n)},  {"v", std::vector<float>(n)},
                                       {"Nx", std::vector<float>(n)}, {"Ny", std::vector<float>(n)},
                                       {"Nz", std::vector<float>(n)}, {"K", std::vector<float>(n)},
                                       {"H", std::vector<float>(n)}};
    render::RayStats stats;
    for (int y = 0; y < job.height; ++y)
        for (int x = 0; x < job.width; ++x) {
            const size_t i = size_t(y) * job.width + x;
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
    io::writeExrChannels(path, job.width, job.height, ch);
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
         Arguments::withDefault("Image size", QStringLiteral("%1x%2").arg(render::kDefaultWidth)
                                                  .arg(render::kDefaultHeight)),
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
    });
    if (!arguments.parse(args))
        return kSuccess;
    const std::string out = arguments.required("output", "-o OUT").toStdString();

    render::RenderJob job;
    auto& settings = job.settings;
    settings.geometry.method = arguments.method();
    settings.geometry.evaluator = arguments.evaluator();
    std::tie(job.width, job.height) = arguments.size("size", render::kMaxImageSide);
    settings.samplesPerPixel = arguments.integer("spp", 1, render::kMaxSamplesPerPixel);
    settings.threads = arguments.integer("threads", 0, render::kMaxThreads);
    settings.geometry.tessellationLevel =
        arguments.integer("tess", 1, render::kMaxTessellationLevel);
    settings.geometry.subdivision.flatness = arguments.number("flatness", -1, 1);
    settings.geometry.subdivision.maxDepth =
        arguments.integer("max-depth", 1, render::kMaxSubdivisionDepth);
    settings.geometry.newtonTolerance = arguments.number("tolerance", 0, 1e30);

    const QString path = arguments.file(0);
    auto scene = std::make_shared<const core::Scene>(loadScene(path));
    job.camera = scene->effectiveCamera(double(job.width) / job.height);
    const render::RenderScene renderScene(scene, settings.geometry);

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
        io::writeImage(out, shaded.image);
        if (render::isCurvature(*mode))
            std::printf("%s curvature: white 0, full red +%.6g, full blue -%.6g (%s), %zu pixels on patches\n",
                        arguments.value("shade").toUtf8().constData(), shaded.range, shaded.range,
                        analysis.range > 0 ? "--range" : "98th percentile of |value|", shaded.hits);
        if (arguments.isSet("aov"))
            writeAov(arguments.value("aov").toStdString(), renderScene, job);
        return kSuccess;
    }
    const bool terminal = isatty(fileno(stderr));
    const render::RenderResult result = render::renderBlocking(renderScene, job, [&](double f) {
        if (terminal)
            std::fprintf(stderr, "\rrendering %3d%%", static_cast<int>(std::lround(f * 100)));
    });
    if (terminal)
        std::fputs("\n", stderr);
    io::writeImage(out, render::toImage(result.film));
    if (arguments.isSet("aov"))
        writeAov(arguments.value("aov").toStdString(), renderScene, job);
    if (arguments.isSet("stats")) {
        const auto& s = result.stats;
        QJsonObject o{{"method", QString::fromUtf8(render::toString(settings.geometry.method))},
                      {"evaluator", QString::fromUtf8(core::toString(settings.geometry.evaluator))},
                      {"width", job.width},
                      {"height", job.height},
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
