#pragma once
// One Open CASCADE face as one trimmed B-spline patch: the surface converted to NURBS (exactly,
// for analytic surfaces), periodic surfaces opened, the wires' curves on the surface chained
// into trim loops (outer wire kind 0, the others holes) and moved into the domain by whole
// periods, a loop along the domain's edges dropped, reversed faces mirrored in u so Su x Sv
// points out of the solid. Internal to io: Open CASCADE's types appear only in io/src.
#include "patchwork/core/BSplineSurface.h"
#include "patchwork/core/Scene.h"
#include "patchwork/core/Trim.h"

#include <TopoDS_Face.hxx>

#include <string>
#include <vector>

namespace io::detail {

struct FacePatch {
    core::BSplineSurface surface;
    std::vector<core::TrimLoop> trims;
    std::vector<std::string> healed; // what was mended on the way, for the import's report
    double edgeTolerance = 0;        // the largest of its edges' (core::PatchObject)
};

// Throws core::Error (an edge without a curve on the surface, trims far outside it) or
// Standard_Failure.
FacePatch convertFace(const TopoDS_Face& face);

// Open CASCADE's triangulation of the face (BRepMesh, a thousandth of its size), its normals,
// triangles wound so they face out of the solid: what a face that cannot become a patch is kept
// as. Throws core::Error when even that fails.
core::Mesh faceTriangulation(const TopoDS_Face& face);

// The reverse, for export: one face per region of the patch (an island inside a hole is a face
// of its own on the same surface), the surface clamped, the trim curves as the edges' curves on
// it (3D curves built from them within `tolerance`), outer wires counter-clockwise in (u, v) and
// holes clockwise. Throws core::Error naming what Open CASCADE refused.
std::vector<TopoDS_Face> makeFaces(const core::PatchObject& patch, double tolerance);

// Open CASCADE's session length unit (xstep.cascade.unit) as it was, put back when this goes:
// an import transfers in its file's unit and an export writes without converting, and neither
// may leave the process-wide setting changed for the next reader or writer.
class SessionUnitGuard {
public:
    SessionUnitGuard();
    ~SessionUnitGuard();
    SessionUnitGuard(const SessionUnitGuard&) = delete;
    SessionUnitGuard& operator=(const SessionUnitGuard&) = delete;

private:
    std::string m_before;
};

} // namespace io::detail
