#pragma once
// Every scene file Patchwork opens, by extension: s3d (its own), STEP and IGES (imported
// through Open CASCADE). The CLI and the editor read files through this one door.
#include "patchwork/core/Scene.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace io {

struct LoadedScene {
    core::Scene scene;
    std::vector<std::string> warnings; // "FILE:LINE: ..." for s3d; "Face N: ..." for CAD files
    std::string format;                // "s3d", "STEP", "IGES"
    std::string lengthUnit;            // CAD files: the file's unit (the scene's coordinates)
    size_t sourceFaces = 0;            // CAD files: faces in the file
};

// .s3d, .step, .stp, .iges, .igs (any case).
bool isSceneFile(const std::string& path);
bool isImportedFormat(const std::string& path); // STEP or IGES: saved as s3d, not in place

// Throws core::Error (BadInput naming file and line or entity, Io, Cancelled).
LoadedScene readSceneFile(const std::string& path,
                          const std::function<void(double)>& progress = {},
                          const std::atomic<bool>* cancel = nullptr);

} // namespace io
