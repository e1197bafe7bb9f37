#pragma once
// Every scene file Patchwork opens, by extension: s3d (its own), STEP and IGES (imported
// through Open CASCADE), OBJ with free-form surfaces. The CLI and the editor read and write
// files through this one door.
#include "patchwork/io/CadImport.h"

#include "patchwork/core/Scene.h"

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace io {

struct LoadedScene {
    core::Scene scene;
    std::vector<std::string> warnings; // "FILE:LINE: ..." for s3d; "Face N: ..." for CAD files
    std::string format;                // "s3d", "STEP", "IGES", "OBJ"
    std::string lengthUnit;            // CAD files: the file's unit (the scene's coordinates)
    size_t sourceFaces = 0;            // CAD files: faces in the file
    std::optional<CadImportReport> cad; // CAD files: what became of every face
};

// .s3d, .step, .stp, .iges, .igs, .obj (any case).
bool isSceneFile(const std::string& path);
bool isImportedFormat(const std::string& path); // STEP, IGES, OBJ: saved as s3d, not in place

// Where a scene can be written, by extension: .s3d (everything), .obj (patches and meshes),
// .step/.stp and .iges/.igs (the patches); what a format cannot carry is named in a warning.
bool isWritableSceneFile(const std::string& path);

struct SceneWriteOptions {
    std::string lengthUnit; // STEP and IGES: the unit the coordinates are in; empty: millimetres
};

struct WrittenScene {
    std::string format;                // "s3d", "STEP", "IGES", "OBJ"
    std::string summary;               // one line for a status bar or a terminal
    std::vector<std::string> warnings; // what the format could not carry
};

// Atomic; throws core::Error naming the path.
WrittenScene writeSceneFile(const core::Scene& scene, const std::string& path,
                            const SceneWriteOptions& options = {});

// Throws core::Error (BadInput naming file and line or entity, Io, Cancelled).
LoadedScene readSceneFile(const std::string& path,
                          const std::function<void(double)>& progress = {},
                          const std::atomic<bool>* cancel = nullptr);

} // namespace io
