#include "Commands.h"

#include "core/S3dReader.h"
#include "core/Text.h"
#include "render/BlockingRender.h"
#include "render/ImageOutput.h"

#include <QCommandLineParser>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>
#include <unistd.h>

namespace cli {

namespace {

int positiveInt(const QCommandLineParser& p, const QString& name, int lo, int hi) {
    bool ok = false;
    const int v = p.value(name).toInt(&ok);
    if (!ok || v < lo || v > hi)
        throw UsageError(
            core::cat("--", name.toStdString(), " takes a whole number in ", lo, "..", hi));
    return v;
}

double number(const QCommandLineParser& p, const QString& name, double lo, double hi) {
    bool ok = false;
    const double v = p.value(name).toDouble(&ok);
    if (!ok || !(v >= lo && v <= hi))
        throw UsageError(core::cat("--", name.toStdString(), " takes a number in ", lo, "..", hi));
    return v;
}

// One ray through each pixel centre: distance, patch index, parameters, unit normal.
std::string writeAov(const std::string& path, const render::RenderScene& scene,
                     const render::RenderJob& job) {
    const size_t n = size_t(job.width) * job.height;
    std::vector<render::Channel> ch = {{"Z", std::vector<float>(n)},  {"id", std::vector<float>(n)},
                                       {"u", std::vector<float>(n)},  {"v", std::vector<float>(n)},
                                       {"Nx", std::vector<float>(n)}, {"Ny", std::vector<float>(n)},
                                       {"Nz", std::vector<float>(n)}};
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
        }
    return render::writeExrChannels(path, job.width, job.height, ch);
}

} // namespace

int runRender(const QStringList& args) {
    QCommandLineParser parser;
    parser.setApplicationDescription("Ray-trace an s3d scene from its camera.");
    parser.addHelpOption();
    parser.addPositionalArgument("FILE", "s3d scene");
    parser.addOptions({
        {{"o", "output"}, "Image to write: .png, .exr or .tif.", "OUT"},
        {"method", "direct (default) or tessellated.", "M", "direct"},
        {"evaluator", "deboor (default) or basis.", "E", "deboor"},
        {"size", "Image size (default 800x600).", "WxH", "800x600"},
        {"spp", "Samples per pixel (default 1).", "N", "1"},
        {"threads", "Worker threads (default: one per core).", "N", "0"},
        {"tess", "Tessellation steps per knot span (default 8).", "N", "8"},
        {"flatness", "Subdivision flatness threshold (default 0.8).", "F", "0.8"},
        {"max-depth", "Subdivision depth bound (default 4).", "D", "4"},
        {"tolerance", "Newton tolerance in world units (default: 1e-9 of the scene size).", "T",
         "0"},
        {"aov", "Also write an EXR with Z, id, u, v, Nx, Ny, Nz per pixel centre.", "AOV.exr"},
        {"stats", "Print one JSON object of statistics to stdout."},
    });
    if (!parser.parse(QStringList{"render"} + args))
        throw UsageError(parser.errorText().toStdString());
    if (parser.isSet("help")) {
        std::fputs(qPrintable(parser.helpText()), stdout);
        return kSuccess;
    }
    if (parser.positionalArguments().size() != 1)
        throw UsageError("render takes exactly one FILE");
    if (!parser.isSet("output"))
        throw UsageError("-o OUT is required");

    render::RenderJob job;
    auto& settings = job.settings;
    const auto method = render::methodFromString(parser.value("method").toStdString());
    if (!method)
        throw UsageError("--method must be direct or tessellated");
    settings.geometry.method = *method;
    const auto evaluator = core::evaluatorFromString(parser.value("evaluator").toStdString());
    if (!evaluator)
        throw UsageError("--evaluator must be deboor or basis");
    settings.geometry.evaluator = *evaluator;
    std::tie(job.width, job.height) = parseSize(parser.value("size"), 16384);
    settings.samplesPerPixel = positiveInt(parser, "spp", 1, 4096);
    settings.threads = positiveInt(parser, "threads", 0, 256);
    settings.geometry.tessellationLevel = positiveInt(parser, "tess", 1, 256);
    settings.geometry.subdivision.flatness = number(parser, "flatness", -1, 1);
    settings.geometry.subdivision.maxDepth = positiveInt(parser, "max-depth", 1, 12);
    settings.geometry.newtonTolerance = number(parser, "tolerance", 0, 1e30);

    const QString path = parser.positionalArguments().front();
    auto scene = std::make_shared<const core::Scene>(loadScene(path));
    job.camera = scene->effectiveCamera(double(job.width) / job.height);
    const render::RenderScene renderScene(scene, settings.geometry);

    const bool terminal = isatty(fileno(stderr));
    const render::RenderResult result = render::renderBlocking(renderScene, job, [&](double f) {
        if (terminal)
            std::fprintf(stderr, "\rrendering %3d%%", static_cast<int>(std::lround(f * 100)));
    });
    if (terminal)
        std::fputs("\n", stderr);
    const std::string out = parser.value("output").toStdString();
    if (const std::string error = render::writeImage(out, result.film); !error.empty())
        throw InputError(error);
    if (parser.isSet("aov"))
        if (const std::string error = writeAov(parser.value("aov").toStdString(), renderScene, job);
            !error.empty())
            throw InputError(error);
    if (parser.isSet("stats")) {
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
                      {"boxes", static_cast<qint64>(s.boxes)},
                      {"triangles", static_cast<qint64>(s.triangles)}};
        std::fputs(QJsonDocument(o).toJson(QJsonDocument::Compact).constData(), stdout);
        std::fputs("\n", stdout);
    }
    return kSuccess;
}

} // namespace cli
