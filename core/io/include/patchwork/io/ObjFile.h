#pragma once
// Wavefront OBJ with its free-form part (the 3.0 appendix), written in the project since no
// library Debian ships reads it. Read: `v` (with weights), `vp`, `cstype [rat] bezier|bspline`,
// `deg`, `curv2`, `surf` with `parm u|v`, `trim` and `hole` (each piece a range of a `curv2`),
// `curv` (curves in space), `end`; `o`/`g` name the patches and curves; polygonal `v`/`f`/`l`
// become meshes. Other types (taylor, bmatrix, cardinal) are refused, special curves and
// unknown statements left out with a warning naming the line. Written: every patch as a
// `cstype [rat] bspline` surface with its trim loops, every curve as a `curv`, every mesh as
// faces or a line, numbers with 17 significant digits, so s3d -> OBJ -> s3d is exact for the
// geometry, the trims and the names (materials, cameras and lights stay in s3d).
#include "patchwork/core/Scene.h"

#include <string>
#include <vector>

namespace io {

struct ObjReadResult {
    core::Scene scene;
    std::vector<std::string> warnings; // "FILE:LINE: ..."
};

// Throws core::Error naming the file and line (BadInput), or the file (Io).
ObjReadResult readObj(const std::string& text, const std::string& fileName);
ObjReadResult readObjFile(const std::string& path);

// The scene as OBJ text; `warnings` receives what OBJ does not carry.
std::string writeObj(const core::Scene& scene, std::vector<std::string>* warnings = nullptr);

} // namespace io
