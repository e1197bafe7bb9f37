#include "patchwork/io/SceneFile.h"

#include "patchwork/io/AtomicFile.h"
#include "patchwork/io/CadExport.h"
#include "patchwork/io/CadImport.h"
#include "patchwork/io/CadImportProcess.h"
#include "patchwork/io/ObjFile.h"

#include "patchwork/core/S3dReader.h"
#include "patchwork/core/S3dWriter.h"
#include "patchwork/core/Text.h"


namespace io {

bool isImportedFormat(const std::string& path) {
    return isCadFile(path) || lowercaseExtension(path) == ".obj";
}

bool isSceneFile(const std::string& path) {
    return lowercaseExtension(path) == ".s3d" || isImportedFormat(path);
}

std::string CadImportReport::summary() const {
    return core::cat(format, " file, length unit ", lengthUnit, ", ", faces, " faces: ", patches,
                     " exact patches (", healed, " healed), ", meshFallbacks, " meshes, ", lost,
                     " lost");
}

LoadedScene readSceneFile(const std::string& path, const std::function<void(double)>& progress,
                          const std::atomic<bool>* cancel) {
    LoadedScene loaded;
    if (isCadFile(path)) {
        CadImportResult r = importCadIsolated(path, progress, cancel); // a stranger's file
        loaded.scene = std::move(r.scene);
        loaded.warnings = std::move(r.report.warnings);
        loaded.format = r.report.format;
        loaded.lengthUnit = r.report.lengthUnit;
        loaded.sourceFaces = r.report.faces;
        loaded.cad = std::move(r.report);
        return loaded;
    }
    if (lowercaseExtension(path) == ".obj") {
        ObjReadResult r = readObjFile(path);
        loaded.scene = std::move(r.scene);
        loaded.warnings = std::move(r.warnings);
        loaded.format = "OBJ";
        return loaded;
    }
    core::S3dReadResult r = core::readS3dFile(path);
    loaded.scene = std::move(r.scene);
    loaded.warnings = std::move(r.warnings);
    loaded.format = "s3d";
    return loaded;
}

bool isWritableSceneFile(const std::string& path) {
    const std::string ext = lowercaseExtension(path);
    return ext == ".s3d" || ext == ".obj" || isCadFile(path);
}

WrittenScene writeSceneFile(const core::Scene& scene, const std::string& path,
                            const SceneWriteOptions& options) {
    WrittenScene written;
    if (lowercaseExtension(path) == ".s3d") {
        writeFileAtomically(path, core::writeS3d(scene));
        written.format = "s3d";
        written.summary = core::cat(scene.patches.size(), " patches, ", scene.meshes.size(),
                                    " meshes as s3d");
        return written;
    }
    if (lowercaseExtension(path) == ".obj") {
        writeFileAtomically(path, writeObj(scene, &written.warnings));
        written.format = "OBJ";
        written.summary = core::cat("OBJ: ", scene.patches.size(), " free-form surfaces, ",
                                    scene.meshes.size(), " meshes");
        return written;
    }
    if (!isCadFile(path))
        throw core::Error::badInput(
            "cannot write this kind of scene file (use .s3d, .obj, .step, .stp, .iges or .igs)",
            path);
    CadExportOptions cad;
    if (!options.lengthUnit.empty())
        cad.lengthUnit = options.lengthUnit;
    const CadExportReport report = exportCad(scene, path, cad);
    written.format = report.format;
    written.warnings = report.warnings;
    if (!scene.meshes.empty())
        written.warnings.push_back(core::cat(scene.meshes.size(), " triangle mesh(es) not written: ",
                                             report.format, " here carries the patches"));
    written.summary = core::cat(report.format, ": ", report.faces, " faces (", report.solids,
                                " solids, ", report.shells, " open shells, ", report.freeEdges,
                                " free edges), unit ", cad.lengthUnit);
    return written;
}

} // namespace io
