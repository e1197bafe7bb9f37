#include "Commands.h"

#include "Arguments.h"

#include "patchwork/core/S3dReader.h"
#include "patchwork/core/S3dWriter.h"
#include "patchwork/io/AtomicFile.h"

#include <cstdio>

namespace cli {

core::Scene loadScene(const QString& path) {
    return loadSceneFile(path).scene;
}

io::LoadedScene loadSceneFile(const QString& path) {
    io::LoadedScene loaded = io::readSceneFile(path.toStdString());
    for (const auto& warning : loaded.warnings)
        std::fprintf(stderr, "warning: %s\n", warning.c_str());
    return loaded;
}

int runConvert(const QStringList& args) {
    Arguments arguments("convert", "Read a scene (s3d, STEP or IGES) and write it as s3d.");
    arguments.positional("IN", "scene to read: .s3d, .step/.stp or .iges/.igs");
    arguments.positional("OUT", "s3d file to write (replaced atomically)");
    if (!arguments.parse(args))
        return kSuccess;
    if (!arguments.file(1).endsWith(".s3d", Qt::CaseInsensitive))
        throw core::Error::usage("convert writes s3d files; STEP and IGES export are not "
                                 "there yet",
                                 "OUT");
    const core::Scene scene = loadScene(arguments.file(0));
    io::writeFileAtomically(arguments.file(1).toStdString(), core::writeS3d(scene));
    return kSuccess;
}

} // namespace cli
