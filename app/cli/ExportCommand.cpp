#include "Commands.h"

#include "core/S3dReader.h"
#include "core/Text.h"
#include "render/MeshExport.h"

#include <QCommandLineParser>

#include <cstdio>

namespace cli {

int runExport(const QStringList& args) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Tessellate the patches (and plain meshes) of a scene and write them as a mesh.");
    parser.addHelpOption();
    parser.addPositionalArgument("FILE", "s3d scene");
    parser.addOptions({
        {{"o", "output"}, "Mesh to write: .obj, .ply, .stl or .off.", "OUT"},
        {"tess", "Uniform tessellation: steps per knot span (default 8).", "N"},
        {"tolerance", "Adaptive tessellation to this chordal tolerance (world units).", "E"},
        {"patch", "Export only patch I (0-based index of the T block).", "I"},
        {"evaluator", "deboor (default) or basis.", "E", "deboor"},
        {"no-normals", "Do not write vertex normals."},
    });
    if (!parser.parse(QStringList{"export"} + args))
        throw UsageError(parser.errorText().toStdString());
    if (parser.isSet("help")) {
        std::fputs(qPrintable(parser.helpText()), stdout);
        return kSuccess;
    }
    if (parser.positionalArguments().size() != 1)
        throw UsageError("export takes exactly one FILE");
    if (!parser.isSet("output"))
        throw UsageError("-o OUT is required");
    if (parser.isSet("tess") && parser.isSet("tolerance"))
        throw UsageError("give --tess N or --tolerance E, not both");
    render::ExportOptions options;
    bool ok = true;
    if (parser.isSet("tess")) {
        options.level = parser.value("tess").toInt(&ok);
        if (!ok || options.level < 1 || options.level > 1024)
            throw UsageError("--tess takes a whole number in 1..1024");
    }
    if (parser.isSet("tolerance")) {
        options.tolerance = parser.value("tolerance").toDouble(&ok);
        if (!ok || !(options.tolerance > 0))
            throw UsageError("--tolerance takes a number > 0");
    }
    if (parser.isSet("patch")) {
        const int index = parser.value("patch").toInt(&ok);
        if (!ok || index < 0)
            throw UsageError("--patch takes a non-negative whole number");
        options.patches = {index};
    }
    const auto evaluator = core::evaluatorFromString(parser.value("evaluator").toStdString());
    if (!evaluator)
        throw UsageError("--evaluator must be deboor or basis");
    options.evaluator = *evaluator;
    options.normals = !parser.isSet("no-normals");

    const core::Scene scene = loadScene(parser.positionalArguments().front());
    try {
        const render::ExportReport r =
            render::exportMesh(scene, options, parser.value("output").toStdString());
        std::printf("%s: %zu triangles, %zu vertices, largest measured deviation %.3g\n",
                    qPrintable(parser.value("output")), r.triangles, r.vertices, r.maxDeviation);
    } catch (const render::ExportError& e) {
        throw InputError(e.what());
    }
    return kSuccess;
}

} // namespace cli
