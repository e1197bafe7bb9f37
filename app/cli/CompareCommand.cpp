#include "Commands.h"

#include "Arguments.h"

#include "patchwork/core/S3dReader.h"
#include "patchwork/render/Comparison.h"

#include <QDir>

#include <cstdio>
#include <unistd.h>

namespace cli {

int runCompare(const QStringList& args) {
    const QString defaultSize =
        QStringLiteral("%1x%2").arg(render::kDefaultWidth).arg(render::kDefaultHeight);
    Arguments arguments("compare",
                        "Render the scene with every method and evaluator, compare each with a "
                        "converged reference, and write images, difference maps, report.html "
                        "and report.csv.");
    arguments.positional("FILE", "s3d scene");
    arguments.options({
        {"out", "Folder for the report (created if missing).", "DIR"},
        {"size", Arguments::withDefault("Image size", defaultSize), "WxH", defaultSize},
        {"threads", "Worker threads (default: one per core).", "N", "0"},
    });
    if (!arguments.parse(args))
        return kSuccess;
    const QString out = arguments.required("out", "--out DIR");
    const auto [width, height] = arguments.size("size", 8192);
    const int threads = arguments.integer("threads", 0, render::kMaxThreads);
    if (!QDir().mkpath(out))
        throw core::Error::io("cannot create the folder", out.toStdString());

    auto scene =
        std::make_shared<const core::Scene>(loadScene(arguments.file(0)));
    const core::Camera camera = scene->effectiveCamera(double(width) / height);
    const bool terminal = isatty(fileno(stderr));
    const auto compared = render::runComparison(
        scene, camera, width, height, threads, out.toStdString(),
        [&](double f, const std::string& step) {
            if (terminal)
                std::fprintf(stderr, "\r%3d%% %-60s", int(f * 100), step.c_str());
        });
    if (!compared)
        throw compared.error();
    const render::ComparisonResult& r = *compared;
    if (terminal)
        std::fputs("\n", stderr);
    std::printf("%-40s %4s %9s %8s %9s %8s %9s %10s %8s\n", "variant", "spp", "seconds", "Mrays/s",
                "RMSE", "PSNR", "visible%", "silhouette", "failures");
    auto row = [](const render::ComparisonRow& c) {
        std::printf("%-40s %4d %9.4f %8.2f %9.5f %8.2f %9.3f %10zu %8llu\n",
                    c.variant.label.c_str(), c.variant.settings.samplesPerPixel, c.stats.seconds,
                    c.stats.raysPerSecond() * 1e-6, c.difference.rmse, c.difference.psnr,
                    c.difference.visiblePercent, c.silhouetteMismatch,
                    static_cast<unsigned long long>(c.stats.rays.newtonFailures));
    };
    for (const auto& c : r.rows)
        row(c);
    row(r.reference);
    std::printf("report: %s\n", qPrintable(QDir(out).filePath(QString::fromStdString(r.html))));
    return kSuccess;
}

} // namespace cli
