#include "Commands.h"

#include "core/S3dReader.h"
#include "core/S3dWriter.h"
#include "render/FileOutput.h"

#include <QCommandLineParser>

#include <cstdio>

namespace cli {

core::Scene loadScene(const QString& path) {
    try {
        core::S3dReadResult result = core::readS3dFile(path.toStdString());
        for (const auto& warning : result.warnings)
            std::fprintf(stderr, "warning: %s\n", warning.c_str());
        return std::move(result.scene);
    } catch (const core::S3dError& e) {
        throw InputError(e.what());
    }
}

void saveTextAtomically(const QString& path, const std::string& text) {
    if (const std::string problem = render::writeFileAtomically(path.toStdString(), text);
        !problem.empty())
        throw InputError(problem);
}

std::pair<int, int> parseSize(const QString& text, int limit) {
    const QStringList parts = text.split('x');
    bool okW = false, okH = false;
    const int w = parts.size() == 2 ? parts[0].toInt(&okW) : 0;
    const int h = parts.size() == 2 ? parts[1].toInt(&okH) : 0;
    if (!okW || !okH || w < 1 || h < 1 || w > limit || h > limit)
        throw UsageError("--size takes WxH, each 1.." + std::to_string(limit));
    return {w, h};
}

int runConvert(const QStringList& args) {
    QCommandLineParser parser;
    parser.setApplicationDescription("Read an s3d scene and write it out again (normalised).");
    parser.addHelpOption();
    parser.addPositionalArgument("IN", "s3d file to read");
    parser.addPositionalArgument("OUT", "s3d file to write (replaced atomically)");
    if (!parser.parse(QStringList{"convert"} + args))
        throw UsageError(parser.errorText().toStdString());
    if (parser.isSet("help")) {
        std::fputs(qPrintable(parser.helpText()), stdout);
        return kSuccess;
    }
    const QStringList files = parser.positionalArguments();
    if (files.size() != 2)
        throw UsageError("convert takes exactly two files: IN OUT");
    const core::Scene scene = loadScene(files[0]);
    saveTextAtomically(files[1], core::writeS3d(scene));
    return kSuccess;
}

} // namespace cli
