#include "patchwork/io/SceneFile.h"

#include "patchwork/io/CadImport.h"

#include "patchwork/core/S3dReader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace io {

namespace {
std::string extensionOf(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}
} // namespace

bool isImportedFormat(const std::string& path) {
    return isCadFile(path);
}

bool isSceneFile(const std::string& path) {
    return extensionOf(path) == ".s3d" || isCadFile(path);
}

LoadedScene readSceneFile(const std::string& path, const std::function<void(double)>& progress,
                          const std::atomic<bool>* cancel) {
    LoadedScene loaded;
    if (isCadFile(path)) {
        CadImportResult r = importCad(path, progress, cancel);
        loaded.scene = std::move(r.scene);
        loaded.warnings = std::move(r.report.warnings);
        loaded.format = r.report.format;
        loaded.lengthUnit = r.report.lengthUnit;
        loaded.sourceFaces = r.report.faces;
        return loaded;
    }
    core::S3dReadResult r = core::readS3dFile(path);
    loaded.scene = std::move(r.scene);
    loaded.warnings = std::move(r.warnings);
    loaded.format = "s3d";
    return loaded;
}

} // namespace io
