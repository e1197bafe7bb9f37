// Patchwork patches as Open CASCADE faces (see CadFaces.h): the export direction.
#include "CadFaces.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/SurfaceEdits.h"
#include "patchwork/core/Text.h"

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepLib.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <ShapeFix_Face.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array1OfPnt2d.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>

#include <algorithm>
#include <optional>

namespace io::detail {
namespace {

// Distinct knots and their multiplicities, as Open CASCADE takes them.
struct KnotsAndMultiplicities {
    TColStd_Array1OfReal knots;
    TColStd_Array1OfInteger multiplicities;
};

KnotsAndMultiplicities split(const std::vector<double>& flat) {
    std::vector<double> distinct;
    std::vector<int> counts;
    for (double k : flat) {
        if (!distinct.empty() && k == distinct.back()) {
            ++counts.back();
        } else {
            distinct.push_back(k);
            counts.push_back(1);
        }
    }
    KnotsAndMultiplicities out{TColStd_Array1OfReal(1, int(distinct.size())),
                               TColStd_Array1OfInteger(1, int(distinct.size()))};
    for (size_t i = 0; i < distinct.size(); ++i) {
        out.knots(int(i) + 1) = distinct[i];
        out.multiplicities(int(i) + 1) = counts[i];
    }
    return out;
}

Handle(Geom_BSplineSurface) toGeomSurface(const core::BSplineSurface& original) {
    const core::BSplineSurface s = core::clamped(original);
    const int nu = s.count(core::ParamDir::U), nv = s.count(core::ParamDir::V);
    TColgp_Array2OfPnt poles(1, nu, 1, nv);
    TColStd_Array2OfReal weights(1, nu, 1, nv);
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const glm::dvec3& p = s.point(i, j);
            poles(i + 1, j + 1) = gp_Pnt(p.x, p.y, p.z);
            weights(i + 1, j + 1) = s.weight(i, j);
        }
    const KnotsAndMultiplicities u = split(s.knots(core::ParamDir::U));
    const KnotsAndMultiplicities v = split(s.knots(core::ParamDir::V));
    const int du = s.degree(core::ParamDir::U), dv = s.degree(core::ParamDir::V);
    if (s.isRational())
        return new Geom_BSplineSurface(poles, weights, u.knots, v.knots, u.multiplicities,
                                       v.multiplicities, du, dv);
    return new Geom_BSplineSurface(poles, u.knots, v.knots, u.multiplicities, v.multiplicities,
                                   du, dv);
}

Handle(Geom2d_BSplineCurve) toGeomCurve(const core::TrimCurve& original) {
    const core::TrimCurve c = original.clamped();
    const int n = int(c.points.size());
    TColgp_Array1OfPnt2d poles(1, n);
    TColStd_Array1OfReal weights(1, n);
    for (int i = 0; i < n; ++i) {
        poles(i + 1) = gp_Pnt2d(c.points[size_t(i)].x, c.points[size_t(i)].y);
        weights(i + 1) = c.weights.empty() ? 1.0 : c.weights[size_t(i)];
    }
    const KnotsAndMultiplicities k = split(c.knots);
    if (c.weights.empty())
        return new Geom2d_BSplineCurve(poles, k.knots, k.multiplicities, c.degree);
    return new Geom2d_BSplineCurve(poles, weights, k.knots, k.multiplicities, c.degree);
}

core::TrimLoop reversedLoop(const core::TrimLoop& loop) {
    core::TrimLoop r{loop.kind, {}};
    for (auto c = loop.curves.rbegin(); c != loop.curves.rend(); ++c) {
        core::TrimCurve t = *c;
        std::reverse(t.points.begin(), t.points.end());
        std::reverse(t.weights.begin(), t.weights.end());
        std::reverse(t.knots.begin(), t.knots.end());
        const double sum = t.knots.front() + t.knots.back();
        for (double& k : t.knots)
            k = sum - k;
        r.curves.push_back(std::move(t));
    }
    return r;
}

TopoDS_Wire makeWire(const core::TrimLoop& loop, bool counterClockwise,
                     const Handle(Geom_Surface)& surface) {
    const bool flip = (core::trimLoopSignedArea(loop) > 0) != counterClockwise;
    const core::TrimLoop oriented = flip ? reversedLoop(loop) : loop;
    BRepBuilderAPI_MakeWire wire;
    for (const core::TrimCurve& c : oriented.curves) {
        BRepBuilderAPI_MakeEdge edge(toGeomCurve(c), surface);
        if (!edge.IsDone())
            throw core::Error::badInput("Open CASCADE refused a trim curve as an edge");
        wire.Add(edge.Edge());
        if (!wire.IsDone())
            throw core::Error::badInput("the trim curves do not join into a wire");
    }
    return wire.Wire();
}

// Whether `p` lies inside `loop` alone (as an outer loop: a lone hole would count the domain).
bool encloses(const core::TrimLoop& loop, glm::dvec2 p, double u0, double u1, double v0, double v1) {
    core::TrimLoop outer = loop;
    outer.kind = core::TrimLoop::Kind::Outer;
    return core::TrimRegion({outer}, u0, u1, v0, v1).contains(p.x, p.y);
}

// A point of the loop away from the others' curves (they do not cross), to test nesting with.
glm::dvec2 probe(const core::TrimLoop& loop) {
    const core::TrimCurve& c = loop.curves.front();
    const std::vector<double> breaks = c.spanBreaks();
    return c.evaluate(0.5 * (breaks[0] + breaks[1]));
}

} // namespace

std::vector<TopoDS_Face> makeFaces(const core::PatchObject& patch, double tolerance) {
    const Handle(Geom_BSplineSurface) surface = toGeomSurface(patch.surface);
    const auto [u0, u1] = patch.surface.domain(core::ParamDir::U);
    const auto [v0, v1] = patch.surface.domain(core::ParamDir::V);
    std::vector<TopoDS_Face> faces;
    auto finish = [&](TopoDS_Face face) {
        BRepLib::BuildCurves3d(face, tolerance);
        ShapeFix_Face fix(face);
        fix.SetPrecision(tolerance);
        fix.Perform();
        faces.push_back(fix.Face());
    };
    if (patch.trims.empty()) {
        BRepBuilderAPI_MakeFace face(surface, u0, u1, v0, v1, tolerance);
        if (!face.IsDone())
            throw core::Error::badInput("Open CASCADE refused the surface as a face");
        faces.push_back(face.Face());
        return faces;
    }
    // Nesting depth by the even-odd rule; with no outer loop the domain's rectangle is depth 0.
    const std::vector<core::TrimLoop>& loops = patch.trims;
    const bool implicitOuter =
        std::none_of(loops.begin(), loops.end(),
                     [](const core::TrimLoop& l) { return l.kind == core::TrimLoop::Kind::Outer; });
    std::vector<int> depth(loops.size(), implicitOuter ? 1 : 0);
    std::vector<std::optional<size_t>> parent(loops.size());
    for (size_t a = 0; a < loops.size(); ++a) {
        const glm::dvec2 p = probe(loops[a]);
        for (size_t b = 0; b < loops.size(); ++b)
            if (a != b && encloses(loops[b], p, u0, u1, v0, v1))
                ++depth[a];
    }
    for (size_t a = 0; a < loops.size(); ++a) { // the innermost loop around it
        const glm::dvec2 p = probe(loops[a]);
        for (size_t b = 0; b < loops.size(); ++b)
            if (a != b && depth[b] == depth[a] - 1 && encloses(loops[b], p, u0, u1, v0, v1))
                parent[a] = b;
    }
    if (implicitOuter) {
        BRepBuilderAPI_MakeFace face(surface, u0, u1, v0, v1, tolerance);
        if (!face.IsDone())
            throw core::Error::badInput("Open CASCADE refused the surface as a face");
        BRepBuilderAPI_MakeFace withHoles(face.Face());
        for (size_t a = 0; a < loops.size(); ++a)
            if (depth[a] == 1)
                withHoles.Add(makeWire(loops[a], false, surface));
        finish(withHoles.Face());
    }
    for (size_t outer = 0; outer < loops.size(); ++outer) {
        if (depth[outer] % 2 != 0)
            continue;
        BRepBuilderAPI_MakeFace face(surface, makeWire(loops[outer], true, surface), true);
        if (!face.IsDone())
            throw core::Error::badInput(
                core::cat("Open CASCADE refused trim loop ", outer + 1, " as a face boundary"));
        for (size_t hole = 0; hole < loops.size(); ++hole)
            if (parent[hole] == outer)
                face.Add(makeWire(loops[hole], false, surface));
        finish(face.Face());
    }
    return faces;
}

} // namespace io::detail
