#pragma once
// Scenes out as STEP (AP214) and IGES (5.3, B-rep entities 186/510) through Open CASCADE:
// every patch a B-spline face (its trim loops the edges' curves on the surface, an island a face
// of its own), faces whose edges coincide sewn into shells, closed shells made solids; patch
// colours as XDE face colours, patch names as face names, the scene's name as the product's.
#include "patchwork/core/Scene.h"

#include <string>
#include <vector>

namespace io {

struct CadExportOptions {
    std::string lengthUnit = "MM"; // the unit the coordinates are in, as Open CASCADE names it
    double sewingTolerance = 0;    // 0: 1e-6 of the scene's bounding-box diagonal
    std::string productName;       // empty: the file's stem
};

struct CadExportReport {
    std::string format; // "STEP" or "IGES"
    size_t faces = 0, shells = 0, solids = 0;
    size_t freeEdges = 0; // boundary edges shared by no second face (an open shell's rim)
    std::vector<std::string> warnings; // patches left out, each saying which and why
};

// Writes atomically; throws core::Error naming the path (unwritable, nothing to write) or the
// patch Open CASCADE refused when it refuses all of them.
CadExportReport exportCad(const core::Scene& scene, const std::string& path,
                          const CadExportOptions& options = {});

} // namespace io
