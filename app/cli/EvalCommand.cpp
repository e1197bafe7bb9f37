#include "Commands.h"

#include "core/Evaluator.h"
#include "core/S3dReader.h"
#include "core/Text.h"

#include <QCommandLineParser>
#include <QFile>
#include <QRegularExpression>

#include <cmath>
#include <cstdio>
#include <vector>

namespace cli {

namespace {

struct UvSample {
    double u, v;
    std::string origin; // where it came from, for error messages
};

double parseNumber(const QString& text, const std::string& origin) {
    bool ok = false;
    const double value = text.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(value))
        throw InputError(origin + ": '" + text.toStdString() + "' is not a finite number");
    return value;
}

std::vector<UvSample> readUvFile(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        throw InputError(path.toStdString() + ": cannot open: " + file.errorString().toStdString());
    std::vector<UvSample> samples;
    int lineNo = 0;
    while (!file.atEnd()) {
        ++lineNo;
        const QString line = QString::fromUtf8(file.readLine()).section('#', 0, 0).trimmed();
        if (line.isEmpty())
            continue;
        const QStringList fields = line.split(QRegularExpression("[\\s,]+"), Qt::SkipEmptyParts);
        const std::string origin = core::cat(path.toStdString(), ":", lineNo);
        if (fields.size() != 2)
            throw InputError(origin + ": expected two numbers 'u v', found " +
                             std::to_string(fields.size()) + " field(s)");
        samples.push_back({parseNumber(fields[0], origin), parseNumber(fields[1], origin), origin});
    }
    return samples;
}

} // namespace

int runEval(const QStringList& args) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Evaluate a patch: one line 'x y z sux suy suz svx svy svz' per (u,v), numbers as %.17g.");
    parser.addHelpOption();
    parser.addOption({"patch", "0-based index I of the T block in file order.", "I"});
    parser.addOption({"uv", "One parameter pair.", "U,V"});
    parser.addOption({"uv-file", "File with one 'u v' pair per line.", "F"});
    parser.addOption({"evaluator", "deboor (default) or basis.", "NAME", "deboor"});
    parser.addPositionalArgument("FILE", "s3d file");
    if (!parser.parse(QStringList{"eval"} + args))
        throw UsageError(parser.errorText().toStdString());
    if (parser.isSet("help")) {
        std::fputs(qPrintable(parser.helpText()), stdout);
        return kSuccess;
    }
    if (parser.positionalArguments().size() != 1)
        throw UsageError("eval takes exactly one FILE");
    if (!parser.isSet("patch"))
        throw UsageError("--patch I is required");
    if (parser.isSet("uv") == parser.isSet("uv-file"))
        throw UsageError("give exactly one of --uv U,V and --uv-file F");
    const auto evaluator = core::evaluatorFromString(parser.value("evaluator").toStdString());
    if (!evaluator)
        throw UsageError("--evaluator must be deboor or basis");
    bool ok = false;
    const int patchIndex = parser.value("patch").toInt(&ok);
    if (!ok || patchIndex < 0)
        throw UsageError("--patch takes a non-negative whole number");

    std::vector<UvSample> samples;
    if (parser.isSet("uv")) {
        const QStringList parts = parser.value("uv").split(',');
        if (parts.size() != 2)
            throw UsageError("--uv takes U,V (two numbers separated by a comma)");
        samples.push_back({parseNumber(parts[0], "--uv"), parseNumber(parts[1], "--uv"), "--uv"});
    } else {
        samples = readUvFile(parser.value("uv-file"));
    }

    const QString path = parser.positionalArguments().front();
    const core::Scene scene = loadScene(path);
    if (patchIndex >= static_cast<int>(scene.patches.size()))
        throw InputError(core::cat(path.toStdString(), ": --patch ", patchIndex,
                                   " does not exist: the file has ", scene.patches.size(),
                                   " patch(es)"));
    const core::BSplineSurface& surface = scene.patches[patchIndex].surface;
    const auto [u0, u1] = surface.domain(core::ParamDir::U);
    const auto [v0, v1] = surface.domain(core::ParamDir::V);
    for (const auto& s : samples)
        if (s.u < u0 || s.u > u1 || s.v < v0 || s.v > v1)
            throw InputError(core::cat(s.origin, ": (", s.u, ", ", s.v,
                                       ") lies outside the domain [", u0, ", ", u1, "] x [", v0,
                                       ", ", v1, "]"));
    for (const auto& s : samples) {
        const core::SurfacePoint p = core::evaluate(*evaluator, surface, s.u, s.v);
        std::printf("%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", p.position.x,
                    p.position.y, p.position.z, p.du.x, p.du.y, p.du.z, p.dv.x, p.dv.y, p.dv.z);
    }
    return kSuccess;
}

} // namespace cli
