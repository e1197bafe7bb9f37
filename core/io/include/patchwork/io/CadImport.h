#pragma once
// STEP (AP203/214/242) and IGES files in, through Open CASCADE: every face becomes a trimmed
// B-spline patch (analytic surfaces converted exactly to NURBS), its wires' curves on the
// surface its trim loops (outer wire kind 0, inner wires holes), reversed faces turned so their
// normals point out of solids.
#include "patchwork/core/Scene.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace io {

// What became of every face: faces = patches + meshFallbacks + lost, and lost is meant to be 0.
struct CadImportReport {
    std::string format;       // "STEP" or "IGES"
    std::string lengthUnit;   // the file's, in which the scene's coordinates are given
    size_t faces = 0;         // faces in the file
    size_t patches = 0;       // faces that became exact trimmed patches
    size_t healed = 0;        // of those, faces mended on the way (each said in `healing`)
    size_t meshFallbacks = 0; // faces kept as Open CASCADE's triangulation, a mesh named after it
    size_t lost = 0;          // faces neither: each named in `warnings`
    std::vector<std::string> healing;  // "NAME: what was mended"
    std::vector<std::string> warnings; // faces kept as meshes or lost, each saying which and why
    // "STEP file, length unit MM, 36 faces: 32 exact patches (4 healed), 4 meshes, 0 lost"
    std::string summary() const;
};

struct CadImportResult {
    core::Scene scene;
    CadImportReport report;
};

// Whether this build reads and writes STEP and IGES (PATCHWORK_WITH_OPENCASCADE); without it
// importCad and exportCad throw BadInput saying so.
bool hasOpenCascade();

// Whether `path` names a STEP or IGES file (by its extension: .step .stp .iges .igs), and which
// of the two; one list for reading and writing, with or without Open CASCADE (SceneFile.cpp).
bool isCadFile(const std::string& path);
bool isStepFile(const std::string& path); // .step .stp

// Reads the file. `progress` (0..1) may be called from this thread; `cancel` stops the import
// between faces (the result is then a core::Error of kind Cancelled). A file Open CASCADE cannot
// read is a BadInput error naming it; a face that cannot be converted is left out with a warning
// naming the face.
// faceNames: STEP faces' own names (Open CASCADE's read.stepcaf.subshapes.name). Its subshape
// walk crashes on some malformed files that read without it; the isolated import reads such a
// file again without them.
struct CadReadOptions {
    bool faceNames = true;
};
CadImportResult importCad(const std::string& path,
                          const std::function<void(double)>& progress = {},
                          const std::atomic<bool>* cancel = nullptr,
                          const CadReadOptions& options = {});

} // namespace io
