#include "Commands.h"

#include "Arguments.h"

#include "patchwork/core/S3dReader.h"
#include "patchwork/core/S3dWriter.h"
#include "patchwork/io/AtomicFile.h"

#include <cstdio>

namespace cli {

core::Scene loadScene(const QString& path) {
    core::S3dReadResult result = core::readS3dFile(path.toStdString());
    for (const auto& warning : result.warnings)
        std::fprintf(stderr, "warning: %s\n", warning.c_str());
    return std::move(result.scene);
}

int runConvert(const QStringList& args) {
    Arguments arguments("convert", "Read an s3d scene and write it out again (normalised).");
    arguments.positional("IN", "s3d file to read");
    arguments.positional("OUT", "s3d file to write (replaced atomically)");
    if (!arguments.parse(args))
        return kSuccess;
    const core::Scene scene = loadScene(arguments.file(0));
    io::writeFileAtomically(arguments.file(1).toStdString(), core::writeS3d(scene));
    return kSuccess;
}

} // namespace cli
