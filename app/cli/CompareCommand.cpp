#include "Commands.h"

#include "core/S3dReader.h"
#include "render/Comparison.h"

#include <QCommandLineParser>
#include <QDir>

#include <cstdio>
#include <unistd.h>

namespace cli {

int runCompare(const QStringList& args) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Render the scene with every method and evaluator, compare each with a converged "
        "reference, and write images, difference maps, report.html and report.csv.");
    parser.addHelpOption();
    parser.addPositionalArgument("FILE", "s3d scene");
    parser.addOptions({
        {"out", "Folder for the report (created if missing).", "DIR"},
        {"size", "Image size (default 800x600).", "WxH", "800x600"},
        {"threads", "Worker threads (default: one per core).", "N", "0"},
    });
    if (!parser.parse(QStringList{"compare"} + args))
        throw UsageError(parser.errorText().toStdString());
    if (parser.isSet("help")) {
        std::fputs(qPrintable(parser.helpText()), stdout);
        return kSuccess;
    }
    if (parser.positionalArguments().size() != 1)
        throw UsageError("compare takes exactly one FILE");
    if (!parser.isSet("out"))
        throw UsageError("--out DIR is required");
    const auto [width, height] = parseSize(parser.value("size"), 8192);
    bool okT = false;
    const int threads = parser.value("threads").toInt(&okT);
    if (!okT || threads < 0 || threads > 256)
        throw UsageError("--threads takes a whole number in 0..256");
    const QString out = parser.value("out");
    if (!QDir().mkpath(out))
        throw InputError(out.toStdString() + ": cannot create the folder");

    auto scene =
        std::make_shared<const core::Scene>(loadScene(parser.positionalArguments().front()));
    const core::Camera camera = scene->effectiveCamera(double(width) / height);
    const bool terminal = isatty(fileno(stderr));
    render::ComparisonResult r;
    try {
        r = render::runComparison(scene, camera, width, height, threads, out.toStdString(),
                                  [&](double f, const std::string& step) {
                                      if (terminal)
                                          std::fprintf(stderr, "\r%3d%% %-60s", int(f * 100),
                                                       step.c_str());
                                  });
    } catch (const std::runtime_error& e) {
        throw InputError(e.what());
    }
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
