#pragma once
// A face's wires as trim loops (internal to io, see CadFaces.h): pcurves as B-splines in the
// surface's (u, v), chained head to tail, moved into the domain by whole periods or to where
// their edges are on the surface; and where the edges are in space, to check the result by.
#include "patchwork/core/Trim.h"

#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TopoDS_Face.hxx>
#include <gp_Pnt.hxx>

#include <glm/vec2.hpp>

#include <string>
#include <vector>

namespace io::detail {

std::vector<double> flatKnots(const TColStd_Array1OfReal& sequence);

struct Box {
    glm::dvec2 lo{1e300}, hi{-1e300};
};

// Where the loops' curves go: sampled as core::trimLoopProblem checks them (16 a knot span;
// twice that here), so a surface over this box holds the trims as the check sees them. Not the
// control points' box: a circle's control square reaches 41% past the circle.
Box boxOf(const std::vector<core::TrimLoop>& loops);

// An edge's curve on the surface and in space at one parameter (the two share it): where the
// pcurve says the edge is, and where it is.
struct EdgeSample {
    glm::dvec2 uv;
    gp_Pnt point;
    double tolerance;
};

// Whether the surface at every sample's (u, v) + `by` is within ten times the edge's tolerance
// of where the edge is (outside the domain: the boundary spans continued, as Open CASCADE and
// core::extendedDomain both continue them).
bool fitsEdges(const Geom_BSplineSurface& surface, const std::vector<EdgeSample>& samples,
               glm::dvec2 by, double size);

// The face's wires as loops (outer wire kind Outer), each moved by whole periods (0: none) so
// its middle lies in the first, or to where its edges are; what was moved is said in `healed`,
// the edges' samples (moved with their loops) appended to `placed`. Throws core::Error for an
// edge without a curve on the surface.
// The diagonal of the face's bounding box (1 for an empty one): the scale of 3D checks.
double faceSize(const TopoDS_Face& face);

std::vector<core::TrimLoop> loopsOf(const TopoDS_Face& face, double size,
                                    const Geom_BSplineSurface& surface,
                                    double uStart, double uPeriod, double vStart, double vPeriod,
                                    std::vector<std::string>& healed,
                                    std::vector<EdgeSample>& placed);

} // namespace io::detail
