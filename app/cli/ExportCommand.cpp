#include "Commands.h"

#include "Arguments.h"

#include "patchwork/core/S3dReader.h"
#include "patchwork/core/Text.h"
#include "patchwork/io/MeshExport.h"


#include <cstdio>
#include <limits>

namespace cli {

int runExport(const QStringList& args) {
    const io::ExportOptions defaults;
    Arguments arguments(
        "export", "Tessellate the patches (and plain meshes) of a scene and write them as a mesh.");
    arguments.positional("FILE", "s3d scene");
    arguments.options({
        {{"o", "output"}, "Mesh to write: .obj, .ply, .stl or .off.", "OUT"},
        {"tess",
         Arguments::withDefault("Uniform tessellation: steps per knot span",
                                QString::number(defaults.level)),
         "N"},
        {"tolerance", "Adaptive tessellation to this chordal tolerance (world units).", "E"},
        {"patch", "Export only patch I (0-based index of the T block).", "I"},
        evaluatorOption(),
        {"no-normals", "Do not write vertex normals."},
    });
    if (!arguments.parse(args))
        return kSuccess;
    const std::string output = arguments.required("output", "-o OUT").toStdString();
    if (arguments.isSet("tess") && arguments.isSet("tolerance"))
        throw core::Error::usage("give --tess N or --tolerance E, not both", "--tess");
    io::ExportOptions options;
    if (arguments.isSet("tess"))
        options.level = arguments.integer("tess", 1, 1024);
    if (arguments.isSet("tolerance")) {
        options.tolerance = arguments.number("tolerance", 0, 1e30);
        if (!(options.tolerance > 0))
            throw core::Error::usage("--tolerance takes a number > 0", "--tolerance");
    }
    if (arguments.isSet("patch"))
        options.patches = {arguments.integer("patch", 0, std::numeric_limits<int>::max())};
    options.evaluator = arguments.evaluator();
    options.normals = !arguments.isSet("no-normals");

    const core::Scene scene = loadScene(arguments.file(0));
    const io::ExportReport r = io::exportMesh(scene, options, output);
    std::printf("%s: %zu triangles, %zu vertices, deviation at most %.3g\n",
                output.c_str(), r.triangles, r.vertices, r.maxDeviation);
    return kSuccess;
}

} // namespace cli
